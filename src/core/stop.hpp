// SPDX-License-Identifier: LGPL-3.0-or-later
// The one check of a long search for a reason to stop early
// (Solve_options::deadline and ::cancel).
#ifndef PONYX_CORE_STOP_HPP
#define PONYX_CORE_STOP_HPP
#include <ponyx/error.hpp>
#include <ponyx/options.hpp>

#include <atomic>
#include <chrono>

namespace ponyx::internal {

/// Throws Cancelled_error once *cancel is set, Deadline_error once the clock
/// passes the deadline.
inline void check_stop(std::chrono::steady_clock::time_point deadline, const std::atomic<bool>* cancel) {
  if (cancel && cancel->load(std::memory_order_relaxed)) throw Cancelled_error();
  if (std::chrono::steady_clock::now() > deadline) throw Deadline_error();
}
inline void check_stop(const Solve_options& o) { check_stop(o.deadline, o.cancel); }

}  // namespace ponyx::internal
#endif
