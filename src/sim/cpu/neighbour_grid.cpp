#include "sim/cpu/neighbour_grid.h"
