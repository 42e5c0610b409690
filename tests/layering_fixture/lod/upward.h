#pragma once
// Layering fixture: lod reaching up into view.
#include "view/scene.h"
