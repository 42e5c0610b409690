#pragma once
// Layering fixture: a renderer header.
