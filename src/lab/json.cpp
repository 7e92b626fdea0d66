// SPDX-License-Identifier: LGPL-3.0-or-later
#include <ponyx/lab/json.hpp>

#include <ponyx/version.hpp>

#include "io/json_dom.hpp"

#include <cmath>

namespace ponyx {

using nlohmann::json;

namespace {
json ratio_json(const Ratio_result& r) {
  return {{"ratio", internal::certified_json(r.ratio)},
          {"online", internal::result_json(r.online)},
          {"optimum", internal::result_json(r.optimum)},
          {"schema_version", result_schema_version}};
}
}  // namespace

std::string to_json(const Float_result& f, const std::string& method, int indent) {
  json j{{"method", method}, {"certified", false}, {"ok", f.ok},
         {"schema_version", result_schema_version}};
  if (!f.ok) {
    j["failure"] = f.failure;
    return j.dump(indent);
  }
  j["case"] = f.case_label;
  j["delivery_time"] = {{"value", f.T}};
  if (f.has_handover)
    j["handovers"] = json::array({{{"time", {{"value", f.t}}},
                                   {"point", {{"x", {{"value", f.x}}}, {"y", {{"value", f.y}}}}}}});
  return j.dump(indent);
}

std::string to_json(const Ratio_result& r, int indent) { return ratio_json(r).dump(indent); }

std::string to_json(const Worst_case_result& w, int indent) {
  json j = ratio_json(w.ratio);
  j["instance"] = internal::instance_json(w.instance);
  j["evaluations"] = w.evaluations;
  j["search"] = {{"algorithm", to_string(w.options.algorithm)}, {"start", to_string(w.options.start)},
                 {"robots", w.options.robots}, {"trials", w.options.trials},
                 {"evaluations_per_trial", w.options.evaluations}, {"seed", w.options.seed}};
  j["convergence"] = json::array();
  for (const auto& [evals, value] : w.convergence) j["convergence"].push_back({evals, value});
  // Theorem 4.1: the supremum of the two-robot ratio.
  j["two_robot_supremum"] = {{"value", (5 + 4 * std::sqrt(2.0)) / 7}, {"formula", "(5 + 4 sqrt 2) / 7"}};
  return j.dump(indent);
}

}  // namespace ponyx
