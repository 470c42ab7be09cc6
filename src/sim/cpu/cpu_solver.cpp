#include "sim/cpu/cpu_solver.h"
