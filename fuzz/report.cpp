#include "fuzz/report.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace circumspect::fuzz {

namespace {


std::string seconds_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, s < 10 ? "%.2f s" : "%.1f s", s);
  return buf;
}

std::string cell_text(const Cell& c) {
  std::size_t total = c.passed + c.failed;
  std::string out;
  if (c.failed) out = std::to_string(c.failed) + "/" + std::to_string(total) + " FAIL";
  else if (total) out = std::to_string(total) + " ok";
  else out = "-";
  if (c.not_run) out += " (" + std::to_string(c.not_run) + " not run)";
  return out;
}

std::string pad(const std::string& s, std::size_t width) {
  // Width in characters: every text in the matrix is ASCII except "×", which is not used here.
  return s.size() >= width ? s + " " : s + std::string(width - s.size(), ' ');
}

std::string finding_title(const Finding& f) {
  std::string kind(verdict_kind_name(f.verdict.kind));
  std::string detail = f.verdict.detail;
  // "threw: …" and "timed out after …" already say their kind; "threw — threw: …" is noise.
  if (detail.rfind(kind + ": ", 0) == 0) detail.erase(0, kind.size() + 2);
  return f.failure.impl + ": " + kind + (detail.empty() ? "" : " — " + detail);
}

}  // namespace

std::vector<SvgHighlight> highlights_of(const std::vector<properties::Violation>& violations) {
  std::vector<SvgHighlight> out;
  for (const auto& v : violations)
    out.push_back(SvgHighlight{v.triangles, v.vertices, {}, v.property + ": " + v.reason});
  return out;
}

std::string finding_svg(const Finding& f) {
  SvgOptions o;
  o.title = finding_title(f);
  o.notes.push_back("from " + f.failure.origin.label + " (" + std::to_string(f.failure.points) +
                    " points), shrunk to " + std::to_string(f.input.points.size()) +
                    (f.hunted.empty() ? "" : " (a smaller instance: " + f.hunted + ")"));
  if (!f.verdict.has_mesh) o.notes.push_back("no mesh: the implementation produced none");
  return render_svg(f.input, f.verdict.has_mesh ? &f.verdict.mesh : nullptr,
                    highlights_of(f.verdict.violations), o);
}

std::string matrix_text(const CampaignResult& r) {
  std::size_t first = 8;
  for (const auto& row : r.rows) first = std::max(first, row.size() + 2);
  std::vector<std::size_t> width;
  for (const auto& impl : r.impls) {
    std::size_t w = impl.size() + 2;
    for (const auto& row : r.rows) w = std::max(w, cell_text(r.cell(impl, row)).size() + 2);
    width.push_back(std::max<std::size_t>(w, 10));
  }
  std::string out = pad("family", first);
  for (std::size_t i = 0; i < r.impls.size(); ++i) out += pad(r.impls[i], width[i]);
  out += "\n";
  for (const auto& row : r.rows) {
    out += pad(row, first);
    for (std::size_t i = 0; i < r.impls.size(); ++i) out += pad(cell_text(r.cell(r.impls[i], row)), width[i]);
    out += "\n";
  }
  out += pad("time", first);
  for (std::size_t i = 0; i < r.impls.size(); ++i) {
    double t = 0;
    for (const auto& row : r.rows) t += r.cell(r.impls[i], row).seconds;
    out += pad(seconds_text(t), width[i]);
  }
  out += "\n";
  char line[256];
  std::snprintf(line, sizeof line,
                "%zu cases in %s (%u jobs, kernel %s%s): %zu failed, %zu not run\n",
                r.cases_run, seconds_text(r.seconds).c_str(), r.jobs, std::string(kernel_name(r.kernel)).c_str(),
                r.shards > 1 ? (", shard " + std::to_string(r.shard + 1) + "/" +
                                std::to_string(r.shards)).c_str()
                             : "",
                r.failures.size(), r.cases_not_run);
  out += line;
  for (const auto& w : r.warnings) out += "warning: " + w + "\n";
  for (std::size_t i = 0; i < r.findings.size(); ++i) {
    const Finding& f = r.findings[i];
    out += "\nFINDING " + std::to_string(i + 1) + ": " + finding_title(f) + "\n";
    out += "  from " + f.failure.origin.label + " (" + std::to_string(f.failure.points) +
           " points); shrunk to " + std::to_string(f.input.points.size()) + " points in " +
           std::to_string(f.shrink_tests) + " tests, " + seconds_text(f.shrink_seconds) +
           (f.hunted.empty() ? "" : " (a smaller instance: " + f.hunted + ")") + "\n";
    if (!f.saved.empty()) out += "  saved as " + f.saved.string() + "\n";
    if (f.input.points.size() <= 64) {
      std::size_t start = 0;
      while (start < f.node_text.size()) {
        std::size_t end = f.node_text.find('\n', start);
        if (end == std::string::npos) end = f.node_text.size();
        out += "    " + f.node_text.substr(start, end - start) + "\n";
        start = end + 1;
      }
    }
  }
  std::size_t more = r.failures.size() - std::min(r.failures.size(), r.findings.size());
  if (more)
    out += "\n" + std::to_string(more) +
           " more failing cases repeat a finding above (same implementation and property); "
           "the JSON output lists every one\n";
  return out;
}

std::string campaign_json(const CampaignResult& r) {
  using Json = nlohmann::json;
  Json cells = Json::array();
  for (const Cell& c : r.cells)
    cells.push_back({{"impl", c.impl}, {"row", c.row}, {"passed", c.passed}, {"failed", c.failed},
                     {"not_run", c.not_run}, {"seconds", c.seconds}});
  auto failure_json = [](const Failure& f) {
    return Json{{"impl", f.impl},           {"row", f.origin.row},
                {"case", f.origin.label},   {"family", f.origin.family},
                {"n", f.origin.n},          {"seed", f.origin.seed},
                {"points", f.points},       {"kind", verdict_kind_name(f.verdict.kind)},
                {"property", f.verdict.property}, {"detail", f.verdict.detail}};
  };
  Json failures = Json::array();
  for (const Failure& f : r.failures) failures.push_back(failure_json(f));
  Json findings = Json::array();
  for (const Finding& f : r.findings)
    findings.push_back({{"failure", failure_json(f.failure)},
                        {"kind", verdict_kind_name(f.verdict.kind)},
                        {"property", f.verdict.property},
                        {"detail", f.verdict.detail},
                        {"shrunk_points", f.input.points.size()},
                        {"shrink_tests", f.shrink_tests},
                        {"hunted", f.hunted},
                        {"saved", f.saved.string()},
                        {"input", f.node_text},
                        {"catch2", f.snippet}});
  Json doc = {{"clean", r.clean()},
              {"exit_status", r.exit_status()},
              {"kernel", kernel_name(r.kernel)},
              {"impls", r.impls},
              {"rows", r.rows},
              {"seconds", r.seconds},
              {"jobs", r.jobs},
              {"shard", {r.shard + 1, r.shards}},
              {"cases_run", r.cases_run},
              {"cases_not_run", r.cases_not_run},
              {"cells", cells},
              {"failures", failures},
              {"findings", findings},
              {"warnings", r.warnings}};
  // Labels and warnings carry file names, which need not be UTF-8: replaced, not fatal.
  return doc.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

std::string campaign_junit(const CampaignResult& r) {
  std::size_t failed_cells = 0;
  for (const Cell& c : r.cells) failed_cells += c.failed > 0;
  auto time_text = [](double s) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f", s);
    return std::string(buf);
  };
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                    "<testsuites name=\"circumspect run\" tests=\"" +
                    std::to_string(r.cells.size()) + "\" failures=\"" +
                    std::to_string(failed_cells) + "\" time=\"" + time_text(r.seconds) + "\">\n";
  for (const std::string& impl : r.impls) {
    std::size_t failures = 0;
    double time = 0;
    for (const std::string& row : r.rows) {
      failures += r.cell(impl, row).failed > 0;
      time += r.cell(impl, row).seconds;
    }
    out += "  <testsuite name=\"" + xml_escape(impl) + "\" tests=\"" +
           std::to_string(r.rows.size()) + "\" failures=\"" + std::to_string(failures) +
           "\" time=\"" + time_text(time) + "\">\n";
    for (const std::string& row : r.rows) {
      const Cell& c = r.cell(impl, row);
      out += "    <testcase classname=\"" + xml_escape(impl) + "\" name=\"" + xml_escape(row) +
             "\" time=\"" + time_text(c.seconds) + "\"";
      if (c.failed == 0 && c.passed == 0) {
        out += std::string(">\n      <skipped message=\"") +
               (c.not_run ? "not run: the time budget ran out" : "no cases") +
               "\"/>\n    </testcase>\n";
        continue;
      }
      if (c.failed == 0) {
        out += "/>\n";
        continue;
      }
      std::string body;
      std::string message;
      for (const Failure& f : r.failures)
        if (f.impl == impl && f.origin.row == row) {
          if (message.empty())
            message = std::string(verdict_kind_name(f.verdict.kind)) + ": " + f.verdict.detail;
          body += f.origin.label + ": " + std::string(verdict_kind_name(f.verdict.kind)) + ": " +
                  f.verdict.detail + "\n";
        }
      for (const Finding& f : r.findings)
        if (f.failure.impl == impl && f.failure.origin.row == row)
          body += "\nshrunk input" + (f.saved.empty() ? "" : " (" + f.saved.string() + ")") +
                  ":\n" + f.node_text;
      out += ">\n      <failure message=\"" + xml_escape(message) + "\">" + xml_escape(body, true) +
             "</failure>\n    </testcase>\n";
    }
    out += "  </testsuite>\n";
  }
  return out + "</testsuites>\n";
}

void write_html_report(const CampaignResult& r, const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  fs::create_directories(dir);
  auto write = [&](const fs::path& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
    out.close();
    if (!out) throw std::runtime_error(path.string() + ": cannot write");
  };
  std::string html =
      "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>circumspect run</title>\n"
      "<style>body{font-family:sans-serif;margin:2em}table{border-collapse:collapse}"
      "td,th{border:1px solid #ccc;padding:2px 8px;text-align:right}td.row{text-align:left}"
      "td.fail{background:#f8d0d0;font-weight:bold}td.ok{background:#e4f4e4}"
      "pre{background:#f4f4f4;padding:8px;overflow:auto}</style></head><body>\n";
  html += "<h1>circumspect run: " + std::string(r.clean() ? "clean" : "findings") + "</h1>\n";
  char line[256];
  std::snprintf(line, sizeof line,
                "<p>%zu cases in %.1f s, kernel %s, %u jobs: %zu failed, %zu not run.</p>\n",
                r.cases_run, r.seconds, std::string(kernel_name(r.kernel)).c_str(), r.jobs, r.failures.size(),
                r.cases_not_run);
  html += line;
  html += "<table><tr><th>family</th>";
  for (const auto& impl : r.impls) html += "<th>" + xml_escape(impl) + "</th>";
  html += "</tr>\n";
  for (const auto& row : r.rows) {
    html += "<tr><td class=\"row\">" + xml_escape(row) + "</td>";
    for (const auto& impl : r.impls) {
      const Cell& c = r.cell(impl, row);
      html += std::string("<td class=\"") + (c.failed ? "fail" : c.passed ? "ok" : "") + "\">" +
              xml_escape(cell_text(c)) + "</td>";
    }
    html += "</tr>\n";
  }
  html += "</table>\n";
  for (const auto& w : r.warnings) html += "<p>warning: " + xml_escape(w) + "</p>\n";
  for (std::size_t i = 0; i < r.findings.size(); ++i) {
    const Finding& f = r.findings[i];
    std::string base = "finding-" + std::to_string(i + 1);
    write(dir / (base + ".svg"), finding_svg(f));
    const std::string ext(input_file_extension(f.input));
    write(dir / (base + ext), f.node_text);
    html += "<h2 id=\"" + base + "\">" + std::to_string(i + 1) + ". " + xml_escape(finding_title(f)) +
            "</h2>\n<p>From " + xml_escape(f.failure.origin.label) + " (" +
            std::to_string(f.failure.points) + " points), shrunk to " +
            std::to_string(f.input.points.size()) + " points in " + std::to_string(f.shrink_tests) +
            " tests." + (f.saved.empty() ? "" : " Saved as <code>" + xml_escape(f.saved.string()) + "</code>.") +
            "</p>\n<img src=\"" + base + ".svg\" alt=\"" + xml_escape(finding_title(f)) + "\">\n";
    if (!f.verdict.violations.empty()) {
      html += "<ul>\n";
      for (const auto& v : f.verdict.violations)
        html += "<li>" + xml_escape(v.property + ": " + v.reason) + "</li>\n";
      html += "</ul>\n";
    }
    html += "<p>Input (<a href=\"" + base + ext + "\">file</a>):</p><pre>" +
            xml_escape(f.node_text, true) + "</pre>\n<p>As a Catch2 test:</p><pre>" +
            xml_escape(f.snippet, true) + "</pre>\n";
  }
  html += "</body></html>\n";
  write(dir / "index.html", html);
}

}  // namespace circumspect::fuzz
