// Stands in for Mesa >= 25.1, which no longer ships OSMesa: render/ must build without
// this header (see tests/render/CMakeLists.txt).
#error "render/ must not include <GL/osmesa.h>: declare what it needs in render/src/osmesa_abi.h"
