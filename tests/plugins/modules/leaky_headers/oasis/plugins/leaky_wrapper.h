// Test fixture for PluginHeadersCheckCatchesCeres: reaches Ceres through leaky_inner.h, which is
// outside the checked folder, so the reported chain has two steps.
#pragma once

#include "leaky_inner.h"
