// `swept view` in a build without the viewer's packages.
#include <ostream>

#include "view.h"

namespace swept::cli {

int runView(const ViewArgs& args, std::ostream& out, std::ostream& err) {
    (void)args;
    (void)out;
    err << "swept view: this swept was built without the viewer (it needs GLFW, Dear ImGui, libepoxy and EGL; "
           "see scripts/setup.sh)\n";
    return kBadInput;
}

}  // namespace swept::cli
