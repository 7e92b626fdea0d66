// A core file that includes an io header: the layer check must reject it.
#include "io/parse.hpp"
