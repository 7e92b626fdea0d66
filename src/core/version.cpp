// SPDX-License-Identifier: LGPL-3.0-or-later
#include <ponyx/version.hpp>

#include <CGAL/version.h>
#include <boost/version.hpp>
#include <gmp.h>
#include <mpfi.h>
#include <mpfr.h>

namespace ponyx {

std::string dependency_versions() {
  return std::string("CGAL ") + CGAL_VERSION_STR + ", GMP " + gmp_version + ", MPFR " + mpfr_get_version() +
         ", MPFI " + MPFI_VERSION_STRING + ", Boost " + std::to_string(BOOST_VERSION / 100000) + "." +
         std::to_string(BOOST_VERSION / 100 % 1000) + "." + std::to_string(BOOST_VERSION % 100);
}

}  // namespace ponyx
