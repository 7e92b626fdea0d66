// SPDX-License-Identifier: LGPL-3.0-or-later
// Solves the paper's Example 4.2 through the library API and prints the
// certified delivery time: T = 3 - sqrt(2) (up to the input rounding of sqrt 2).
#include <ponyx/ponyx.hpp>

#include <iostream>

int main() {
  ponyx::Instance in = ponyx::parse_instance(R"({
    "source": [0, 0], "destination": [1, 0],
    "robots": [{"id": "slow", "position": [0, 0], "speed": "0.414213562373095048801688724209698"},
               {"id": "fast", "position": ["1.414213562373095048801688724209698", 0], "speed": 1}]})");
  ponyx::Result r = ponyx::solve(in, ponyx::Method::automatic);
  std::cout << r.case_label << " " << ponyx::to_exact_string(r.delivery_time.lower) << " "
            << ponyx::to_exact_string(r.delivery_time.upper) << " ponyx " << ponyx::version() << "\n";
  return r.delivery_time.lower < r.delivery_time.upper ? 0 : 1;
}
