#include "planner/field.h"
