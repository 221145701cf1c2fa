#include "shot/shot.h"
