#include "planner/search.h"
