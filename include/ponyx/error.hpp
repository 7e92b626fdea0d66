// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef PONYX_ERROR_HPP
#define PONYX_ERROR_HPP

#include <ponyx/export.hpp>

#include <cstring>
#include <stdexcept>
#include <string>

PONYX_BEGIN_EXPORTS
namespace ponyx {

/// Bad input or usage: the message names the offending field. CLI exit code 2.
class Input_error : public std::runtime_error {
 public:
  explicit Input_error(const std::string& what) : std::runtime_error(what) {}
};

/// A method that cannot handle this instance (e.g. `two-robot` on 3 robots).
class Unsupported_error : public Input_error {
 public:
  using Input_error::Input_error;
};

/// A budget of the search ran out (--max-nodes of `exact` and `grid`): the
/// instance is not wrong, the run was bounded. CLI exit code 2.
class Budget_error : public Unsupported_error {
 public:
  using Unsupported_error::Unsupported_error;
};

/// The time limit ran out (Solve_options::deadline, the CLI's --timeout).
class Deadline_error : public Budget_error {
 public:
  explicit Deadline_error(const std::string& what = "time limit exceeded (--timeout)") : Budget_error(what) {}
};

/// The solve was stopped through Solve_options::cancel.
class Cancelled_error : public Deadline_error {
 public:
  Cancelled_error() : Deadline_error("cancelled (Solve_options::cancel)") {}
};
/// The results could not be written (a full disk, a closed stream). CLI exit
/// code 1. The message is "cannot write the results", with the reason
/// strerror(error_number) when error_number (an errno value) is not 0.
class Output_error : public std::runtime_error {
 public:
  explicit Output_error(int error_number)
      : std::runtime_error(std::string("cannot write the results") +
                           (error_number ? ": " + std::string(std::strerror(error_number)) : "")) {}
};

/// Something that must not happen (a proof step that failed). CLI exit code 1.
class Internal_error : public std::runtime_error {
 public:
  explicit Internal_error(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace ponyx

PONYX_END_EXPORTS
#endif
