#include "planner/layout.h"
