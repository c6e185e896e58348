// Test fixture for PluginHeadersCheckCatchesCeres: a header that includes Ceres.
#pragma once

#include <ceres/version.h>
