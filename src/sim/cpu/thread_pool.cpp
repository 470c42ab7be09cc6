#include "sim/cpu/thread_pool.h"
