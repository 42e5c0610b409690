#pragma once
// Layering fixture: a ui header.
