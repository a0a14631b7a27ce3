// The files a model refers to: the patches of its bpt objects, read from
// BPT files beside the model.
#pragma once

#include <string>
#include <vector>

#include "swept/scene/swp_model.h"

namespace swept {

/// Reads the BPT file of every bpt object into its `patches`. A relative
/// file name is taken from the folder of `modelPath` (the model's own
/// file; "" or "<stdin>" for the current folder), an absolute one as it is.
/// Files are only read, never written. Returns the errors: a file that
/// cannot be read (at the file name in the model), a BPT file that does not
/// parse (at its own line and column, readBpt), a file without patches;
/// empty when every file was read.
[[nodiscard]] std::vector<Diagnostic> loadModelFiles(SwpModel& model, const std::string& modelPath);

}  // namespace swept
