// The SWP model and files, for programs that link swept::io: the core
// (swept/swept.h), the SWP parser and formatter, building a model's curves
// and surfaces and estimating their memory, their exact forms, the mesh
// writers (OBJ, STL, PLY, glTF, 3MF) and SVG, the STEP and IGES writers of
// exact geometry, text as glyph outlines, and the outputs of a run written
// all or none (files, names, temporaries).
#pragma once

#include "swept/swept.h"

#include "swept/scene/budget.h"
#include "swept/scene/build.h"
#include "swept/scene/exact_form.h"
#include "swept/scene/object_kinds.h"
#include "swept/scene/swp_format.h"
#include "swept/scene/swp_model.h"
#include "swept/scene/swp_parse.h"

#include "swept/io/atomic_file.h"
#include "swept/io/bpt.h"
#include "swept/io/expected.h"
#include "swept/io/fd_output.h"
#include "swept/io/file_names.h"
#include "swept/io/font.h"
#include "swept/io/gltf.h"
#include "swept/io/iges.h"
#include "swept/io/mesh_file.h"
#include "swept/io/model_files.h"
#include "swept/io/obj.h"
#include "swept/io/output_set.h"
#include "swept/io/output_target.h"
#include "swept/io/ply.h"
#include "swept/io/printable.h"
#include "swept/io/read_file.h"
#include "swept/io/step.h"
#include "swept/io/stl.h"
#include "swept/io/svg.h"
#include "swept/io/svg_read.h"
#include "swept/io/temporary_files.h"
#include "swept/io/threemf.h"
