// A public core header that includes a solver header: rejected as well.
#include <ponyx/two_robot.hpp>
