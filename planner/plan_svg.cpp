#include "planner/plan_svg.h"
