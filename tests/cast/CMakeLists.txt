liondance_test(cast_test SOURCES asset_generator_test.cpp asset_io_test.cpp character_test.cpp
  costume_pattern_test.cpp costume_stretch_test.cpp gltf_io_test.cpp groom_test.cpp
  lion_head_test.cpp shot_export_test.cpp skinning_test.cpp
  LIBS liondance::cast liondance::shot TinyGLTF::TinyGLTF)

# A test of the exported shot run by an outside tool (PROGRAM, found by find_program): a missing
# tool fails the test rather than skipping it, since scripts/install-deps provides every one and
# a skip would only hide a broken setup. It needs the exported_shot_<mode> fixture.
function(liondance_exported_shot_test name mode program)
  if(program)
    add_test(NAME ${name}_${mode} COMMAND ${program} ${ARGN})
  else()
    add_test(NAME ${name}_${mode}
             COMMAND ${CMAKE_COMMAND} -E false "${name}: tool not found: run scripts/install-deps")
  endif()
  set_tests_properties(${name}_${mode} PROPERTIES FIXTURES_REQUIRED exported_shot_${mode})
endfunction()

# The exported shot must pass the Khronos glTF validator (scripts/install-deps installs it under
# build/tools; LIONDANCE_GLTF_VALIDATOR_MODULES points elsewhere), and Blender (Debian's 3.4)
# must import it as we wrote it: bones at the file's joints and meshes where the file's skins
# put them (scripts/blender-import-check.py).
find_program(LIONDANCE_NODE node)
find_program(LIONDANCE_BLENDER blender)
set(LIONDANCE_GLTF_VALIDATOR_MODULES "${PROJECT_SOURCE_DIR}/build/tools/node_modules"
    CACHE PATH "node_modules folder holding gltf-validator")
foreach(mode linear cubic)
  set(_glb "${CMAKE_CURRENT_BINARY_DIR}/exported_shot_${mode}.glb")
  add_test(NAME gltf_export_${mode}
           COMMAND liondance animate ${PROJECT_SOURCE_DIR}/scenes/default.json --fps 12
                   --interpolation ${mode} --glb ${_glb})
  set_tests_properties(gltf_export_${mode} PROPERTIES FIXTURES_SETUP exported_shot_${mode})
  liondance_exported_shot_test(gltf_validator ${mode} "${LIONDANCE_NODE}"
    ${PROJECT_SOURCE_DIR}/scripts/validate-gltf.js --modules ${LIONDANCE_GLTF_VALIDATOR_MODULES}
    ${_glb})
  liondance_exported_shot_test(blender_import ${mode} "${LIONDANCE_BLENDER}"
    -b --factory-startup --python-exit-code 1
    --python ${PROJECT_SOURCE_DIR}/scripts/blender-import-check.py -- ${_glb})
endforeach()

# Blender sees the lion head's bones (jaw, eyelids, ears, brow under lion_head, animated) when it
# imports the exported shot. Skipped (not failed) where Blender is not installed.
if(LIONDANCE_BLENDER)
  add_test(NAME blender_head_bones
           COMMAND ${LIONDANCE_BLENDER} -b --factory-startup --python-exit-code 1
                   --python ${CMAKE_CURRENT_SOURCE_DIR}/blender_head_bones.py --
                   ${CMAKE_CURRENT_BINARY_DIR}/exported_shot_linear.glb)
else()
  add_test(NAME blender_head_bones COMMAND sh -c "echo 'blender not found: skipped'; exit 77")
endif()
set_tests_properties(blender_head_bones PROPERTIES FIXTURES_REQUIRED exported_shot_linear
                     SKIP_RETURN_CODE 77)
