#pragma once
// Layering fixture: allowed.
#include <vector>

#include "renderer/a.h"
