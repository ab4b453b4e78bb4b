#include "support/test_paths.h"

namespace fingergait::test_support {

const char* source_dir() { return FINGERGAIT_SOURCE_DIR_PATH; }
const char* program() { return FINGERGAIT_EXE_PATH; }

}  // namespace fingergait::test_support
