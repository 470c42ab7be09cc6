#include "sim/cpu/precompute.h"
