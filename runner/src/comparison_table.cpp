#include "walk/runner/comparison_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include <nlohmann/json.hpp>

namespace walk::runner {

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string withUnit(double value, const std::string& unit) {
  std::string text = tableNumber(value);
  if (!unit.empty()) text.append(" ").append(unit);
  return text;
}

std::string statusWords(std::string status) {
  std::replace(status.begin(), status.end(), '_', ' ');
  return status.empty() ? "no status" : status;
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (const char c : s) {
    if (c == '"') q += '"';
    q += c;
  }
  return q + "\"";
}

std::string exact(const std::optional<double>& v) {
  if (!v) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", *v);
  return buf;
}

std::string seedList(const std::vector<unsigned long long>& seeds) {
  std::string s;
  for (const auto seed : seeds) s.append(s.empty() ? "" : ", ").append(std::to_string(seed));
  return s;
}

// Markdown cells must not contain '|'.
std::string cellSafe(std::string s) {
  for (std::size_t i = s.find('|'); i != std::string::npos; i = s.find('|', i + 2)) {
    s.replace(i, 1, "\\|");
  }
  return s;
}

}  // namespace

std::string tableNumber(double value) {
  char buf[48];
  if (!std::isfinite(value)) return value > 0 ? "inf" : (value < 0 ? "-inf" : "nan");
  if (std::fabs(value) >= 100.0) {
    std::snprintf(buf, sizeof buf, "%.0f", value);
  } else {
    std::snprintf(buf, sizeof buf, "%.3g", value);
  }
  return buf;
}

std::string cellText(const std::vector<const ResultRow*>& rows, const Experiment& experiment) {
  if (rows.empty()) return "-";
  const std::size_t n = rows.size();
  std::string text;
  if (!experiment.search) {
    std::size_t fell = 0;
    std::string status;
    std::vector<double> values;
    for (const ResultRow* r : rows) {
      if (!r->survived) {
        ++fell;
        if (status.empty()) status = r->status;
      }
      if (r->value) values.push_back(*r->value);
    }
    if (fell == n) {
      text = statusWords(status);
    } else {
      text = values.empty() ? experiment.metric + " missing" : withUnit(median(values), rows[0]->unit);
      if (fell > 0) text += ", fell " + std::to_string(fell) + "/" + std::to_string(n);
    }
  } else {
    std::vector<double> values, bounds;
    std::size_t none = 0;
    bool at_high = false;
    for (const ResultRow* r : rows) {
      if (r->searched_value && r->value) {
        values.push_back(*r->value);
        if (!r->failed_value) at_high = true;
      } else {
        ++none;
      }
      if (r->bound) bounds.push_back(*r->bound);
    }
    if (values.empty()) {
      text = "nothing survives";
    } else {
      text = (at_high ? "≥ " : "") + withUnit(median(values), rows[0]->unit);
      if (none > 0) text += ", nothing survives " + std::to_string(none) + "/" + std::to_string(n);
    }
    if (experiment.bound == Bound::Capturability) {
      text += bounds.empty() ? " (bound n/a)" : " (bound " + tableNumber(median(bounds)) + ")";
    }
  }
  bool rule = false, all_pass = true;
  for (const ResultRow* r : rows) {
    if (r->pass) {
      rule = true;
      all_pass = all_pass && *r->pass;
    }
  }
  if (rule) text += all_pass ? " ✓" : " ✗";
  return text;
}

std::string markdownTable(const std::vector<ResultRow>& rows, const ExperimentsFile& file,
                          const std::vector<unsigned long long>& seeds) {
  std::string md = "| experiment |";
  std::string rule = "|---|";
  for (const Strategy& s : file.strategies) {
    md += " " + s.name + " |";
    rule += "---|";
  }
  md += "\n" + rule + "\n";
  for (const Experiment& e : file.experiments) {
    md += "| " + e.name + " |";
    for (const Strategy& s : file.strategies) {
      std::vector<const ResultRow*> cell;
      for (const ResultRow& r : rows)
        if (r.experiment == e.name && r.strategy == s.name) cell.push_back(&r);
      md += ' ';
      md += cellSafe(cellText(cell, e));
      md += " |";
    }
    md += "\n";
  }
  md += "\nEach cell: the median over seeds " + seedList(seeds) +
        "; ✓ only if every seed passes the experiment's rule.\n";
  bool any_bound = false;
  for (const Experiment& e : file.experiments) {
    if (e.search) {
      md += "- " + e.name + ": the largest " + e.search->key + " that survives (bisection over [" +
            tableNumber(e.search->low) + ", " + tableNumber(e.search->high) + "] to " +
            tableNumber(e.search->tolerance) + ")" +
            (e.search->report == Search::Report::Impulse ? ", as impulse value x push duration"
                                                         : "");
      any_bound = any_bound || e.bound == Bound::Capturability;
    } else {
      md += "- " + e.name + ": " + e.metric;
    }
    if (!e.pass.empty()) md += "; pass: " + e.pass.describe();
    md += "\n";
  }
  if (any_bound) {
    md += "- bound: LIPM capturability M omega d (omega = sqrt(g / z_c), d from the initial CoM's "
          "ground point to the support polygon's edge along the push) [N·s]\n";
  }
  std::set<std::string> notes;
  bool derived = false;
  for (const ResultRow& r : rows) {
    if (!r.note.empty()) notes.insert(r.note);
    derived = derived || r.survived_derived;
  }
  if (derived) {
    md += "- survived: the summaries have no `survived` field; a run survived when its status is "
          "completed\n";
  }
  for (const std::string& n : notes) md += "- note: " + n + "\n";
  return md;
}

std::string csvTable(const std::vector<ResultRow>& rows) {
  std::string csv =
      "experiment,strategy,seed,kind,status,survived,metric,value,unit,pass,pass_reason,"
      "search_key,searched_value,failed_value,bound,bound_distance,probes,note,command\n";
  for (const ResultRow& r : rows) {
    const std::vector<std::string> fields = {
        r.experiment, r.strategy, std::to_string(r.seed), r.search ? "search" : "run", r.status,
        r.survived ? "true" : "false", r.metric, exact(r.value), r.unit,
        r.pass ? (*r.pass ? "true" : "false") : "", r.pass_reason, r.search_key,
        exact(r.searched_value), exact(r.failed_value), exact(r.bound), exact(r.bound_distance),
        r.search ? std::to_string(r.probes.size()) : "", r.note, r.command};
    for (std::size_t i = 0; i < fields.size(); ++i) {
      csv.append(i > 0 ? "," : "").append(csvField(fields[i]));
    }
    csv += "\n";
  }
  return csv;
}

std::string jsonResults(const std::vector<ResultRow>& rows, const ExperimentsFile& file,
                        const std::vector<unsigned long long>& seeds) {
  using nlohmann::ordered_json;
  const auto opt = [](const std::optional<double>& v) { return v ? ordered_json(*v) : ordered_json(); };
  ordered_json j;
  j["experiments_file"] = file.path;
  j["seeds"] = seeds;
  j["aggregation"] = "table cells: median over the seeds; pass only if every seed passes";
  j["rows"] = ordered_json::array();
  for (const ResultRow& r : rows) {
    ordered_json o;
    o["experiment"] = r.experiment;
    o["strategy"] = r.strategy;
    o["seed"] = r.seed;
    o["kind"] = r.search ? "search" : "run";
    o["status"] = r.status;
    o["survived"] = r.survived;
    o["survived_derived"] = r.survived_derived;
    o["metric"] = r.metric;
    o["value"] = opt(r.value);
    o["unit"] = r.unit;
    o["pass"] = r.pass ? ordered_json(*r.pass) : ordered_json();
    o["pass_reason"] = r.pass_reason;
    if (r.search) {
      o["search_key"] = r.search_key;
      o["low"] = r.low;
      o["high"] = r.high;
      o["searched_value"] = opt(r.searched_value);
      o["failed_value"] = opt(r.failed_value);
      o["bound"] = opt(r.bound);
      o["bound_distance"] = opt(r.bound_distance);
      o["probes"] = ordered_json::array();
      for (const Probe& p : r.probes) {
        o["probes"].push_back(
            {{"value", p.value}, {"survived", p.survived}, {"status", p.status},
             {"command", p.command}});
      }
    }
    o["note"] = r.note;
    o["command"] = r.command;
    j["rows"].push_back(std::move(o));
  }
  return j.dump(2) + "\n";
}

}  // namespace walk::runner
