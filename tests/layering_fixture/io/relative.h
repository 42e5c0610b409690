#pragma once
// Layering fixture: a relative include from io into ui.
#include "../ui/panel.h"
