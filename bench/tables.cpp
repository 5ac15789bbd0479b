// The printed forms of a bench::Table (bench/measure.h).
#include <cstdio>
#include <string>

#include "bench/measure.h"

namespace circumspect::bench {

namespace {

std::string format(const char* pattern, double value) {
  char text[64];
  std::snprintf(text, sizeof text, pattern, value);
  return text;
}

// A value that failed to exist (a run threw, the baseline threw, the first size) is "—".
std::string or_dash(double value, const char* pattern) {
  return value < 0 ? "—" : format(pattern, value);
}

double per_point(double value, const Row& row) {
  return row.points == 0 ? -1 : value / static_cast<double>(row.points);
}

// A cell must not end the row early: '|' is escaped, line breaks become spaces.
std::string cell(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '|') out += "\\|";
    else if (c == '\n' || c == '\r') out += ' ';
    else out += c;
  }
  return out;
}

bool constrained(const Table& table) { return table.expect != "dt"; }

}  // namespace

std::string markdown(const Table& table) {
  const bool pslg = constrained(table);
  std::string out = "| family | n |";
  if (pslg) out += " segments |";
  out += " implementation | ns/point | / " + table.baseline +
         " | growth from previous n | peak heap bytes/point |";
  if (pslg) out += " Steiner |";
  out += " runs | verdict |\n|---|---:|";
  if (pslg) out += "---:|";
  out += "---|---:|---:|---:|---:|";
  if (pslg) out += "---:|";
  out += "---:|---|\n";
  for (const Row& row : table.rows) {
    const Measurement& m = row.measurement;
    const bool ran = m.failure.empty();
    out += "| " + cell(row.family) + " | " + std::to_string(row.points) + " |";
    if (pslg) out += " " + std::to_string(row.segments) + " |";
    out += " " + cell(m.impl) + " | " + or_dash(ran ? per_point(m.seconds * 1e9, row) : -1, "%.0f") +
           " | " + or_dash(ran ? row.ratio : -1, "%.2f") + " | " +
           or_dash(ran ? row.growth : -1, "%.2f") + " | " +
           or_dash(ran && m.peak_bytes >= 0 ? per_point(double(m.peak_bytes), row) : -1, "%.0f") +
           " |";
    if (pslg) out += " " + (ran ? std::to_string(m.steiner) : std::string("—")) + " |";
    out += " " + std::to_string(m.runs) + " | " + cell(m.verdict()) + " |\n";
  }
  return out;
}

std::string text(const Table& table) {
  char line[512];
  std::snprintf(line, sizeof line, "%-18s %9s %8s  %-14s %10s %10s %9s %7s %7s %9s %4s  %s\n",
                "family", "n", "segments", "implementation", "CPU ms", "wall ms", "ns/point",
                ("/" + table.baseline).c_str(), "growth", "peak MB", "runs", "verdict");
  std::string out = line;
  for (const Row& row : table.rows) {
    const Measurement& m = row.measurement;
    const bool ran = m.failure.empty();
    std::snprintf(line, sizeof line, "%-18s %9zu %8zu  %-14s %10s %10s %9s %7s %7s %9s %4d  %s\n",
                  row.family.c_str(), row.points, row.segments, m.impl.c_str(),
                  or_dash(ran ? m.seconds * 1e3 : -1, "%.2f").c_str(),
                  or_dash(ran ? m.wall_seconds * 1e3 : -1, "%.2f").c_str(),
                  or_dash(ran ? per_point(m.seconds * 1e9, row) : -1, "%.0f").c_str(),
                  or_dash(ran ? row.ratio : -1, "%.2f").c_str(),
                  or_dash(ran ? row.growth : -1, "%.2f").c_str(),
                  or_dash(ran && m.peak_bytes >= 0 ? double(m.peak_bytes) / 1048576.0 : -1, "%.1f")
                      .c_str(),
                  m.runs, m.verdict().c_str());
    out += line;
  }
  return out;
}

}  // namespace circumspect::bench
