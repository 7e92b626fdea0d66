// SPDX-License-Identifier: LGPL-3.0-or-later
// The whole library API of libponyx (ponyx::ponyx) in one include:
// numbers and enclosures, instances and results, every solver, the one
// entry point solve(), JSON in and out, batch mode and pictures.
// The research tools (ponyx::lab) have their own headers, <ponyx/lab/...>.
#ifndef PONYX_PONYX_HPP
#define PONYX_PONYX_HPP

#include <ponyx/version.hpp>

#include <ponyx/certified.hpp>
#include <ponyx/error.hpp>
#include <ponyx/instance.hpp>
#include <ponyx/number.hpp>
#include <ponyx/options.hpp>
#include <ponyx/result.hpp>

#include <ponyx/graph_delivery.hpp>
#include <ponyx/grid.hpp>
#include <ponyx/n_robot.hpp>
#include <ponyx/obstacles.hpp>
#include <ponyx/online.hpp>
#include <ponyx/two_robot.hpp>

#include <ponyx/solve.hpp>

#include <ponyx/batch.hpp>
#include <ponyx/graph_io.hpp>
#include <ponyx/io.hpp>
#include <ponyx/svg.hpp>

#endif
