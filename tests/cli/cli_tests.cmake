# CLI tests: exit status, message and time of each command, through expect.sh.
set(EXPECT ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.sh)
set(SCALP $<TARGET_FILE:scalp_tools>)
set(HAIRSIM $<TARGET_FILE:hairsim>)
set(BAD ${CMAKE_CURRENT_BINARY_DIR}/bad_inputs)
set(INVALID ${HAIRLOD_ASSIMP_MODELS}/invalid)
set(LPS ${HAIRLOD_ASSETS_DEFAULT}/heads/lee_perry_smith.obj)

# cli_test(NAME CODE REGEX SECONDS COMMAND...)
function(cli_test name code regex seconds)
  add_test(NAME cli.${name} COMMAND ${EXPECT} ${code} ${regex} ${seconds} -- ${ARGN})
endfunction()

# Help and version.
cli_test(scalp_tools.help 0 "inspect.*synth-head|synth-head.*inspect" 5 ${SCALP} --help)
cli_test(scalp_tools.version 0 "scalp_tools \\(hairlod\\) [0-9]" 5 ${SCALP} --version)
cli_test(scalp_tools.inspect_help 0 "--units" 5 ${SCALP} inspect --help)
cli_test(scalp_tools.no_subcommand 2 "subcommand" 5 ${SCALP})
cli_test(scalp_tools.bad_option 2 "--frobnicate" 5 ${SCALP} inspect --frobnicate x.obj)
cli_test(scalp_tools.bad_axis 2 "AXIS|axis|--up" 5 ${SCALP} inspect ${HAIRLOD_SYNTHETIC_HEAD} --up +W)
cli_test(scalp_tools.bad_units 2 "--units" 5 ${SCALP} inspect ${HAIRLOD_SYNTHETIC_HEAD} --units furlong)
cli_test(scalp_tools.parallel_frame 2 "perpendicular" 5 ${SCALP} inspect ${HAIRLOD_SYNTHETIC_HEAD} --up +Y --front -Y)
cli_test(hairsim.help 0 "hairsim" 5 ${HAIRSIM} --help)
cli_test(hairsim.version 0 "hairsim \\(hairlod\\) [0-9]" 5 ${HAIRSIM} --version)
cli_test(hairsim.no_subcommand 2 "subcommand" 5 ${HAIRSIM})

# Good inputs.
cli_test(inspect.synthetic_head 0 "\"euler_characteristic\": 2" 10
         ${SCALP} inspect ${HAIRLOD_SYNTHETIC_HEAD} --json)
cli_test(inspect.lee_perry_smith 0
         "components: +1.*border edges: +0.*Euler characteristic: 2.*units: +m" 10
         ${SCALP} inspect ${LPS})
cli_test(inspect.human_zae 0 "units: +m  \\(detected" 10
         ${SCALP} inspect ${HAIRLOD_ASSIMP_MODELS}/Collada/human.zae)
cli_test(inspect.malformed2_loads_with_warning 0 "warning: .*malformed2.obj.*DefaultDoesNotExist" 2
         ${SCALP} inspect ${INVALID}/malformed2.obj)

# Failed writes leave nothing behind.
cli_test(synth_head.unwritable 2 "synth_head_unwritable" 5
         ${SCALP} synth-head --out ${HAIRLOD_SYNTHETIC_HEAD}/synth_head_unwritable.obj)

# Bad input: one line naming the file and the problem, exit 2, within 2 s.
foreach(f OutOfMemory.off empty.3ds empty.ase empty.lwo empty.md5mesh empty.obj empty.off
          empty.ply empty.raw empty.smd empty.x emptyIrrMesh.xml malformed.obj)
  cli_test(bad_input.assimp_invalid.${f} 2 "${f}: " 2 ${SCALP} inspect ${INVALID}/${f})
endforeach()
cli_test(bad_input.missing_file 2 "no_such_head.obj: no such file" 2
         ${SCALP} inspect ${BAD}/no_such_head.obj)

add_test(NAME cli.make_bad_inputs
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/make_bad_inputs.sh ${BAD} ${HAIRLOD_SYNTHETIC_HEAD})
set_tests_properties(cli.make_bad_inputs PROPERTIES FIXTURES_SETUP bad_inputs)
foreach(case
    "empty.stl=file is empty"
    "unknown.xyz=unknown mesh format"
    "nan.obj=NaN or infinite"
    "inf.obj=NaN or infinite"
    "point_cloud.obj=no faces"
    "point_cloud.ply=no faces"
    "hostile.ply=refused before parsing"
    "truncated.obj=truncated")
  string(REPLACE "=" ";" pair "${case}")
  list(GET pair 0 file)
  list(GET pair 1 message)
  cli_test(bad_input.${file} 2 "${file}: .*${message}" 2 ${SCALP} inspect ${BAD}/${file})
  set_tests_properties(cli.bad_input.${file} PROPERTIES FIXTURES_REQUIRED bad_inputs)
endforeach()
