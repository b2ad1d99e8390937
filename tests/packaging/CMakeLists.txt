# Packaging checks (label packaging): desktop metadata, install into a temporary prefix (CLI, plugins,
# offscreen render, the SDK example built out of tree), and the .deb's file list.
set(env "LB_BUILD=${CMAKE_BINARY_DIR}" "LB_SOURCE=${CMAKE_SOURCE_DIR}" "LB_GENERATOR=${CMAKE_GENERATOR}")
foreach(name metadata install deb headless_default)
  add_test(NAME test_packaging_${name} COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/check_${name}.sh")
  set_tests_properties(test_packaging_${name} PROPERTIES LABELS packaging ENVIRONMENT "${env}" TIMEOUT 600)
  set_tests_properties(test_packaging_${name} PROPERTIES ENVIRONMENT_MODIFICATION "DISPLAY=unset:;WAYLAND_DISPLAY=unset:")
endforeach()
# Sharded eval/run on a real single-node Slurm (slurm-wlm, munge): array + dependent merge, under 60 s.
add_test(NAME test_packaging_slurm COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/check_slurm.sh")
set_tests_properties(test_packaging_slurm PROPERTIES LABELS packaging ENVIRONMENT "${env}" TIMEOUT 180)
