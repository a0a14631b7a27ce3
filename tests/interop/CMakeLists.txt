# The interoperability tests: each example model (and what `swept demo`
# writes) in each mesh format, written by the CLI and read back by the
# programs users load such files in: three.js's loaders, the Khronos
# glTF-Validator, manifold-3d (run_model.sh, check.mjs). One test per model
# and format, Interop.MODEL.FORMAT; label interop. They need node and the
# packages package-lock.json pins (scripts/setup.sh runs npm ci) and skip
# without them, unless SWEPT_REQUIRE_INTEROP=1.

# The formats to test, one entry per way of writing (FORMAT-ascii: with
# --ascii): add one here when the CLI learns it.
set(SWEPT_INTEROP_FORMATS obj stl stl-ascii ply ply-ascii glb gltf 3mf)
# What `swept demo` writes, in the same notation.
set(SWEPT_INTEROP_DEMO_FORMATS obj)

# Each model is written and checked in all its formats by one run,
# Interop.MODEL.run (run_model.sh: one node process, which costs more to
# start than most checks take); Interop.MODEL.FORMAT then reports that
# format's result (run_result.sh), so each fails on its own, with its own
# output. ctest -R Interop.knot.stl runs Interop.knot.run first by itself.
set(interop_results ${CMAKE_CURRENT_BINARY_DIR}/results)
function(swept_interop_model stem model)
  set(formats ${ARGN})
  add_test(NAME Interop.${stem}.run
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_model.sh $<TARGET_FILE:swept> ${model} ${interop_results}/${stem} ${formats})
  set_tests_properties(Interop.${stem}.run PROPERTIES FIXTURES_SETUP interop_${stem} LABELS interop SKIP_RETURN_CODE 77
    TIMEOUT 300)
  foreach(format ${formats})
    add_test(NAME Interop.${stem}.${format}
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_result.sh ${interop_results}/${stem} ${format})
    set_tests_properties(Interop.${stem}.${format} PROPERTIES FIXTURES_REQUIRED interop_${stem} LABELS interop
      SKIP_RETURN_CODE 77 TIMEOUT 60)
  endforeach()
endfunction()

file(GLOB interop_models CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/*.swp)
foreach(model ${interop_models})
  get_filename_component(stem ${model} NAME_WE)
  set(formats ${SWEPT_INTEROP_FORMATS})
  # examples/demo.swp is the demo's model, the largest: where `swept demo`
  # writes the format, Interop.demo-command tests it in its place.
  if(stem STREQUAL "demo")
    list(REMOVE_ITEM formats ${SWEPT_INTEROP_DEMO_FORMATS})
  endif()
  # A model of curves only (de-casteljau.swp) writes no mesh file.
  file(STRINGS ${model} surface_lines REGEX "^[ \t]*(srev|gcyl|patch|nsurf|bpt|loft)[ \t]")
  if(NOT surface_lines)
    continue()
  endif()
  if(formats)
    swept_interop_model(${stem} ${model} ${formats})
  endif()
endforeach()
swept_interop_model(demo-command demo ${SWEPT_INTEROP_DEMO_FORMATS})

# The cases of their own (run_case.sh: one node process each).
set(interop_cases)

# --up, --drawn-up, --scale and --unit, on small models: the box turns and
# grows, the volume and area grow with it, the 3MF says its unit. Each
# entry: model, format, test name, options.
foreach(case "knot stl up-y-scale-2 --up y --scale 2" "screw 3mf scale-10-inch --scale 10 --unit inch"
    "vase glb up-z --up z" "ribbon ply scale-0.5 --scale 0.5" "bottle stl drawn-up-z --drawn-up z"
    "bottle gltf drawn-up-z --drawn-up z")
  separate_arguments(case)
  list(POP_FRONT case stem format name)
  add_test(NAME Interop.${stem}.${format}.${name}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_case.sh $<TARGET_FILE:swept> ${PROJECT_SOURCE_DIR}/examples/${stem}.swp ${format} ${case})
  list(APPEND interop_cases Interop.${stem}.${format}.${name})
endforeach()

# check.mjs itself, on files of every format made from one model without
# swept's writers: intact ones pass, broken ones fail as they should.
add_test(NAME Interop.CheckerSelfTest
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_case.sh $<TARGET_FILE:swept> ${PROJECT_SOURCE_DIR}/examples/curve-kinds.swp self-test)
list(APPEND interop_cases Interop.CheckerSelfTest)
if(interop_cases)
  set_tests_properties(${interop_cases} PROPERTIES LABELS interop SKIP_RETURN_CODE 77 TIMEOUT 120)
endif()
