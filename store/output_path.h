// Output paths built from names that came from files: they must stay inside the folder the user chose.
// The name rule (sim/names.h) already refuses `..` and `/`; this is the check where the path is made,
// so that no later way of building a name can reach outside.
#pragma once

#include <string>

namespace polywall {

// `folder`/`relative`, when it lies strictly inside `folder` once `..` and symbolic links are resolved.
// Otherwise (an absolute or empty `relative`, a `..` that climbs out, a link that points away) an
// InputError (exit 2), naming the path and the folder.
std::string path_inside(const std::string& folder, const std::string& relative);

}  // namespace polywall
