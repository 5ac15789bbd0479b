#pragma once
// The campaign's results as people and dashboards read them: the matrix on a terminal, JSON,
// JUnit XML, and a static HTML page with a picture of every finding.

#include <filesystem>
#include <string>
#include <vector>

#include "core/svg.h"
#include "fuzz/campaign.h"
#include "properties/check.h"

namespace circumspect::fuzz {

// Rows = families (and "corpus"), columns = implementations; each cell "passed ok" or
// "failed/total FAIL", with a time row; then the findings, each with its shrunk input.
std::string matrix_text(const CampaignResult& result);

std::string campaign_json(const CampaignResult& result);

// One <testsuite> per implementation, one <testcase> per row (a cell), a <failure> per failing
// cell with its first failure and the finding's shrunk input.
std::string campaign_junit(const CampaignResult& result);

// DIR/index.html (the matrix and every finding: description, picture, input, test snippet) and
// DIR/finding-K.svg, DIR/finding-K.node. Throws std::runtime_error when DIR cannot be written.
void write_html_report(const CampaignResult& result, const std::filesystem::path& dir);

// A checker's violations as picture highlights (one per violation, its reason as the label).
std::vector<SvgHighlight> highlights_of(const std::vector<properties::Violation>& violations);

// The picture of one finding.
std::string finding_svg(const Finding& finding);

}  // namespace circumspect::fuzz
