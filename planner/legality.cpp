#include "planner/legality.h"
