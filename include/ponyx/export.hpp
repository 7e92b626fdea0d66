// SPDX-License-Identifier: LGPL-3.0-or-later
// Symbol visibility. The libraries are built with -fvisibility=hidden: what
// ponyx declares between PONYX_BEGIN_EXPORTS and PONYX_END_EXPORTS (every
// ponyx header wraps its declarations so) is exported, and nothing else is:
// not the CGAL, CORE, MPFI or Boost code the solvers instantiate, nor
// anything local to a source file.
#ifndef PONYX_EXPORT_HPP
#define PONYX_EXPORT_HPP

#if defined(__GNUC__) || defined(__clang__)
#define PONYX_BEGIN_EXPORTS _Pragma("GCC visibility push(default)")
#define PONYX_END_EXPORTS _Pragma("GCC visibility pop")
#else
#define PONYX_BEGIN_EXPORTS
#define PONYX_END_EXPORTS
#endif

#endif
