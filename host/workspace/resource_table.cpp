#include "workspace/resource_table.h"

namespace tamarin {

const char* image_access_name(ImageAccess access) {
    switch (access) {
        case ImageAccess::read: return "read";
        case ImageAccess::write: return "write";
        case ImageAccess::read_write: return "read_write";
    }
    return "read_write";
}

}  // namespace tamarin
