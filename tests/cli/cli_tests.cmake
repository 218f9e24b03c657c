# CLI tests: exit status, message and time of each command, through expect.sh.
set(EXPECT ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.sh)
set(SCALP $<TARGET_FILE:scalp_tools>)
set(HAIRSIM $<TARGET_FILE:hairsim>)
set(BAD ${CMAKE_CURRENT_BINARY_DIR}/bad_inputs)
set(INVALID ${HAIRLOD_ASSIMP_MODELS}/invalid)
set(LPS ${HAIRLOD_ASSETS_DEFAULT}/heads/lee_perry_smith.obj)
set(BANGS ${HAIRLOD_ASSETS_DEFAULT}/grooms/Bangs_head.ply)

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
# docs/scene_format.md is what the scene tables document (regenerate: hairsim scene-format > docs/scene_format.md).
add_test(NAME cli.hairsim.scene_format_is_the_docs
         COMMAND sh -c "'$<TARGET_FILE:hairsim>' scene-format | diff -u '${PROJECT_SOURCE_DIR}/docs/scene_format.md' -")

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

# Preprocess: the package, and heads with no plausible scalp, bad overrides
# and requests: one line, exit 2, no package written.
set(PKG ${CMAKE_CURRENT_BINARY_DIR}/packages)
cli_test(preprocess.help 0 "--scheme.*--omit-hidden.*--mask" 5 ${SCALP} preprocess --help)
cli_test(preprocess.synthetic 0 "roots: [0-9]+ .*wrote" 60
         ${SCALP} preprocess --input ${HAIRLOD_SYNTHETIC_HEAD} --out ${PKG}/synthetic)
cli_test(preprocess.scan_by_group_is_refused_when_unknown 2 "--scalp-group 'crown'.*Group" 20
         ${SCALP} preprocess --input ${LPS} --scalp-group crown --out ${PKG}/bad_group)
set(bad_preprocess
  "cube=no plausible scalp: top is flat=${BAD}/cube.obj --up +Y --front +Z"
  "flat_plane=no plausible scalp: no rounded top=${BAD}/flat_plane.obj --up +Y --front +Z"
  "sphere_10m=skull cap breadth 10 m.*--units=${BAD}/sphere_10m.obj --units m --up +Y --front +Z"
  "cube_automatic=cannot find the head's orientation: several mirror planes.*--up AXIS --front AXIS=${BAD}/cube.obj"
  "sphere_automatic=cannot find the head's orientation: several mirror planes.*--up AXIS --front AXIS=${BAD}/sphere_10m.obj"
  "one_axis_only=give both --up and --front=${LPS} --up +Y"
  "wrong_front=implausible scalp, nothing written: left eye to scalp [0-9.e-]+ mm below 10 mm: the scalp covers the face.*--force=${BANGS} --up +X --front +Z"
  "open_head=2 boundary loops=${BAD}/open_head.obj"
  "nonmanifold_head=non-manifold=${BAD}/nonmanifold_head.obj"
  "mask_not_image=mask_not_image.png: not a readable image=${LPS} --mask ${BAD}/mask_not_image.png"
  "mask_too_small=mask_4x4.pgm: mask is 4x4=${LPS} --mask ${BAD}/mask_4x4.pgm"
  "mask_without_uvs=needs texture coordinates=${HAIRLOD_SYNTHETIC_HEAD} --mask ${BAD}/mask_4x4.pgm"
  "unknown_group=no such group or material .*scalp, skin=${HAIRLOD_SYNTHETIC_HEAD} --scalp-group nosuch"
  "too_many_roots=[0-9]{8} requested, more than the limit of 10000000=${HAIRLOD_SYNTHETIC_HEAD} --density 100000")
foreach(case ${bad_preprocess})
  string(REPLACE "=" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 message)
  list(GET parts 2 args)
  separate_arguments(args UNIX_COMMAND "${args}")
  cli_test(bad_preprocess.${name} 2 "${message}" 30 ${SCALP} preprocess --input ${args} --out ${PKG}/bad_${name})
  set_tests_properties(cli.bad_preprocess.${name} PROPERTIES
    FIXTURES_REQUIRED bad_inputs ENVIRONMENT "EXPECT_ABSENT=${PKG}/bad_${name}")
endforeach()

# The study and the report run end to end (small), and draw their charts.
cli_test(study_roots.small 0 "wrote .*uniformity.png" 120
         ${SCALP} study-roots --out ${PKG}/study --max-level 1 --max-baseline-count 20000 --synthetic-subdivisions 3)
cli_test(preprocess.report 0 "wrote .*quality.png" 60
         ${SCALP} preprocess --input ${HAIRLOD_SYNTHETIC_HEAD} --roots 2000 --report --out ${PKG}/report)

# glTF: the Khronos validator on every kind of asset we write (head, scalp and
# roots live in head.glb): 0 errors, 0 warnings.
set(GLTF_VALIDATOR ${PROJECT_BINARY_DIR}/tools/node_modules/gltf-validator)
add_test(NAME gltf.validator_installed COMMAND test -f ${GLTF_VALIDATOR}/package.json)
add_test(NAME gltf.validate_synthetic_package
         COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/gltf/validate_gltf.js ${GLTF_VALIDATOR} ${PKG}/synthetic/head.glb)
set_tests_properties(cli.preprocess.synthetic PROPERTIES FIXTURES_SETUP synthetic_package)
set_tests_properties(gltf.validate_synthetic_package PROPERTIES FIXTURES_REQUIRED synthetic_package
                     PASS_REGULAR_EXPRESSION "head.glb: 0 errors, 0 warnings")

# Render: four views of a package, and bad input.
cli_test(render.synthetic_all_views 0 "wrote .*_top.png" 60
         ${SCALP} render ${PKG}/synthetic --out ${PKG}/renders/synthetic.png --view all --size 256x256)
set_tests_properties(cli.render.synthetic_all_views PROPERTIES FIXTURES_REQUIRED synthetic_package)
cli_test(bad_render.truncated_buffer 2 "truncated.glb: not a readable glTF binary" 10
         sh -c "head -c 4000 ${PKG}/synthetic/head.glb > ${PKG}/truncated.glb && exec ${SCALP} render ${PKG}/truncated.glb --out ${PKG}/renders/t.png")
set_tests_properties(cli.bad_render.truncated_buffer PROPERTIES FIXTURES_REQUIRED synthetic_package)
cli_test(bad_render.missing 2 "no_such_package: no such file" 10
         ${SCALP} render ${PKG}/no_such_package --out ${PKG}/renders/missing.png)
cli_test(bad_render.corrupt 2 "cube.obj: not a readable glTF binary" 10
         ${SCALP} render ${BAD}/cube.obj --out ${PKG}/renders/corrupt.png)
cli_test(bad_render.size_zero 2 "--size 0x0: each side must be" 10
         ${SCALP} render ${PKG}/synthetic --out ${PKG}/renders/zero.png --size 0x0)
cli_test(bad_render.size_huge 2 "--size 100000x100000: each side must be" 10
         ${SCALP} render ${PKG}/synthetic --out ${PKG}/renders/huge.png --size 100000x100000)
cli_test(bad_render.size_text 2 "expected WIDTHxHEIGHT" 10
         ${SCALP} render ${PKG}/synthetic --out ${PKG}/renders/text.png --size big)
set_tests_properties(cli.bad_render.corrupt PROPERTIES FIXTURES_REQUIRED bad_inputs)
foreach(t size_zero size_huge size_text)
  set_tests_properties(cli.bad_render.${t} PROPERTIES FIXTURES_REQUIRED synthetic_package)
endforeach()
cli_test(render.orbit 0 "wrote .*orbit_002.png" 60
         ${SCALP} render ${PKG}/synthetic --out ${PKG}/renders/orbit.png --view orbit --frames 3 --size 128x128)
set_tests_properties(cli.render.orbit PROPERTIES FIXTURES_REQUIRED synthetic_package)
# EGL that cannot start (no vendor library): one line naming the packages to install.
cli_test(bad_render.no_egl 2 "offscreen OpenGL: .*libegl-mesa0 libgl1-mesa-dri" 10
         ${SCALP} render ${PKG}/synthetic --out ${PKG}/renders/no_egl.png)
set_tests_properties(cli.bad_render.no_egl PROPERTIES FIXTURES_REQUIRED synthetic_package
                     ENVIRONMENT "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent/egl_vendor.json;EXPECT_ABSENT=${PKG}/renders/no_egl.png")
cli_test(hair_textures 0 "wrote .*hair_normal_map.png" 20 ${SCALP} hair-textures --out ${PKG}/textures)

# compare-collision: a small run on the synthetic package (every file written,
# the summary's required keys checked by a script), and bad input.
cli_test(compare_collision.synthetic 0 "wrote .*charts" 300
         ${SCALP} compare-collision --package ${PKG}/synthetic --out ${PKG}/collision
         --points 500 --segments 500 --masses 200 --min-timing-s 0.01)
set_tests_properties(cli.compare_collision.synthetic PROPERTIES FIXTURES_REQUIRED synthetic_package
                     FIXTURES_SETUP collision_study)
add_test(NAME compare_collision.summary_keys
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_collision_summary.py ${PKG}/collision)
set_tests_properties(compare_collision.summary_keys PROPERTIES FIXTURES_REQUIRED collision_study)
cli_test(bad_compare_collision.missing 2 "no_such_package.*no head.glb" 10
         ${SCALP} compare-collision --package ${PKG}/no_such_package --out ${PKG}/collision_missing)
set_tests_properties(cli.bad_compare_collision.missing PROPERTIES ENVIRONMENT "EXPECT_ABSENT=${PKG}/collision_missing")

# ccd-benchmark: the benchmark part's unit tests (every file written, no false negative), and bad
# input: a folder that is not there, a file outside the benchmark's layout, a broken row.
cli_test(ccd_benchmark.unit_tests 0 "hairlod edge-edge: 54 of 54 queries fit, 0 false negatives.*hairlod vertex-face: 125 of 125 queries fit, 0 false negatives.*wrote" 120
         ${SCALP} ccd-benchmark --queries ${HAIRLOD_ASSETS_DEFAULT}/ccd/unit-tests --out ${PKG}/ccd --min-timing-s 0)
cli_test(bad_ccd_benchmark.missing 2 "no_such_folder: not a folder" 10
         ${SCALP} ccd-benchmark --queries ${PKG}/no_such_folder --out ${PKG}/ccd_missing)
cli_test(bad_ccd_benchmark.layout 2 "not under a vertex-face or edge-edge folder" 10
         ${SCALP} ccd-benchmark --queries ${BAD}/ccd --out ${PKG}/ccd_layout)
cli_test(bad_ccd_benchmark.row 2 "data.csv:2: not a rational: 0/x" 10
         ${SCALP} ccd-benchmark --queries ${BAD}/ccd_row --out ${PKG}/ccd_row)
foreach(t missing layout row)
  set_tests_properties(cli.bad_ccd_benchmark.${t} PROPERTIES FIXTURES_REQUIRED bad_inputs
                       ENVIRONMENT "EXPECT_ABSENT=${PKG}/ccd_${t}")
endforeach()

# hairsim: a small scene run (frames, index, a render), bad scenes, the two
# benchmarks in their quick forms.
foreach(scene small lod bad_key no_package)
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/cli/scenes/${scene}.json.in ${PKG}/scenes/${scene}.json @ONLY)
endforeach()
cli_test(hairsim.run_small 0 "20 strands x 40 masses, 15 frames.*1 renders" 60
         ${HAIRSIM} run --scene ${PKG}/scenes/small.json --out ${PKG}/run_small)
set_tests_properties(cli.hairsim.run_small PROPERTIES FIXTURES_REQUIRED synthetic_package)
# Memory bounded by the frame, not the run: peak resident memory of 31 and 601 frames.
add_test(NAME cli.hairsim.memory_bounded_by_the_frame
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_memory_bound.py $<TARGET_FILE:hairsim>
                 ${PKG}/synthetic ${PKG}/memory_bound)
set_tests_properties(cli.hairsim.memory_bounded_by_the_frame PROPERTIES FIXTURES_REQUIRED synthetic_package TIMEOUT 180)
# Levels of detail: renders of a run at its levels, the plan, guides, the viewer under Xvfb.
cli_test(hairsim.run_lod 0 "60 strands x 30 masses, 15 frames.*2 renders" 60
         ${HAIRSIM} run --scene ${PKG}/scenes/lod.json --out ${PKG}/run_lod)
set_tests_properties(cli.hairsim.run_lod PROPERTIES FIXTURES_REQUIRED synthetic_package)
cli_test(hairsim.plan_small 0 "wrote .*plan.json" 240
         ${HAIRSIM} plan --scene ${PKG}/scenes/lod.json --out ${PKG}/plan --samples 2 --regions 2
         --divisors 1 --divisors 3 --divisors 10)
set_tests_properties(cli.hairsim.plan_small PROPERTIES FIXTURES_REQUIRED synthetic_package FIXTURES_SETUP plan_small)
add_test(NAME cli.hairsim.plan_small_holds COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_plan.py ${PKG}/plan)
set_tests_properties(cli.hairsim.plan_small_holds PROPERTIES FIXTURES_REQUIRED plan_small)
cli_test(hairsim.guides_small 0 "5000 render strands x 10 points from 20 guides.*draw" 60
         ${HAIRSIM} guides --scene ${PKG}/scenes/lod.json --out ${PKG}/guides --guides 20 --render-strands 5000
         --render-points 10)
set_tests_properties(cli.hairsim.guides_small PROPERTIES FIXTURES_REQUIRED synthetic_package)
cli_test(hairsim.guides_too_many 2 "fewer than the 10000000 render strands" 60
         ${HAIRSIM} guides --scene ${PKG}/scenes/lod.json --out ${PKG}/guides_bad --render-strands 10000000)
set_tests_properties(cli.hairsim.guides_too_many PROPERTIES FIXTURES_REQUIRED synthetic_package)
cli_test(hairsim.view_xvfb 0 "llvmpipe|OpenGL|view" 120
         xvfb-run -a -s "-screen 0 1024x768x24" ${HAIRSIM} view --scene ${PKG}/scenes/lod.json --frames 24
         --zoom-to 7 --spin 40 --width 640 --height 480 --screenshot ${PKG}/view/shot.png --log ${PKG}/view/frames.jsonl)
set_tests_properties(cli.hairsim.view_xvfb PROPERTIES FIXTURES_REQUIRED "synthetic_package;view_dir" FIXTURES_SETUP view_run)
add_test(NAME cli.hairsim.view_dir COMMAND ${CMAKE_COMMAND} -E make_directory ${PKG}/view)
set_tests_properties(cli.hairsim.view_dir PROPERTIES FIXTURES_SETUP view_dir)
add_test(NAME cli.hairsim.view_screenshot COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_view.py
         ${PKG}/view/frames.jsonl ${PKG}/view/shot.png 24)
set_tests_properties(cli.hairsim.view_screenshot PROPERTIES FIXTURES_REQUIRED view_run)
cli_test(hairsim.view_no_display 2 "no display" 20 env -u DISPLAY ${HAIRSIM} view --scene ${PKG}/scenes/lod.json)
set_tests_properties(cli.hairsim.view_no_display PROPERTIES FIXTURES_REQUIRED synthetic_package)

cli_test(hairsim.run_bad_key 2 "bad_key.json: unknown key \"forces.airfriction\"" 10
         ${HAIRSIM} run --scene ${PKG}/scenes/bad_key.json --out ${PKG}/run_bad_key)
set_tests_properties(cli.hairsim.run_bad_key PROPERTIES ENVIRONMENT "EXPECT_ABSENT=${PKG}/run_bad_key")
cli_test(hairsim.run_no_package 2 "no_such_package.*no head.glb" 10
         ${HAIRSIM} run --scene ${PKG}/scenes/no_package.json --out ${PKG}/run_no_package)
set_tests_properties(cli.hairsim.run_no_package PROPERTIES ENVIRONMENT "EXPECT_ABSENT=${PKG}/run_no_package")
cli_test(hairsim.run_missing_scene 2 "nowhere.json" 10 ${HAIRSIM} run --scene ${PKG}/nowhere.json --out ${PKG}/run_nowhere)
cli_test(preprocess.table1_scalp 0 "wrote" 60
         ${SCALP} preprocess --input ${HAIRLOD_SYNTHETIC_HEAD} --scalp-triangles 104 --out ${PKG}/table1)
set_tests_properties(cli.preprocess.table1_scalp PROPERTIES FIXTURES_SETUP table1_package)
cli_test(hairsim.bench_table1_quick 0 "100 clusters SC\\+HC fast.*wrote" 120
         ${HAIRSIM} bench table1 --package ${PKG}/table1 --out ${PKG}/table1_bench --frames 2 --paper-frames 1)
set_tests_properties(cli.hairsim.bench_table1_quick PROPERTIES FIXTURES_REQUIRED table1_package)
cli_test(hairsim.bench_bullet_quick 0 "bullet, 2 substeps x 10 iterations.*bullet, 1 substeps.*wrote .*bullet.md" 120
         ${HAIRSIM} bench bullet --package ${PKG}/table1 --out ${PKG}/bullet --frames 2 --bullet-substeps 2 --ladder 1)
set_tests_properties(cli.hairsim.bench_bullet_quick PROPERTIES FIXTURES_REQUIRED table1_package)
cli_test(hairsim.bench_scale_quick 0 "swept: full head: 50 x 8 simulated, 2000 x 8 drawn.*sdf_grid: every strand: 500 x 8 simulated.*wrote .*scale.png" 120
         ${HAIRSIM} bench scale --package ${PKG}/synthetic --out ${PKG}/scale --guides 50 --masses 8 --render-strands 2000
         --render-points 8 --counts 300 --counts 500 --frames 3 --every-strand-frames 2)
set_tests_properties(cli.hairsim.bench_scale_quick PROPERTIES FIXTURES_REQUIRED synthetic_package)
cli_test(hairsim.bench_scale_too_few_roots 2 "fewer than the 10000000 strands asked \\(preprocess with --roots 10000000\\)" 30
         ${HAIRSIM} bench scale --package ${PKG}/synthetic --out ${PKG}/scale_bad --render-strands 10000000)
set_tests_properties(cli.hairsim.bench_scale_too_few_roots PROPERTIES FIXTURES_REQUIRED synthetic_package
                     ENVIRONMENT "EXPECT_ABSENT=${PKG}/scale_bad")
cli_test(hairsim.bench_stability_quick 0 "wrote" 120
         ${HAIRSIM} bench stability --quick --out ${PKG}/stability)

# --force writes a package a gate refused, the failure as a warning in its manifest.
cli_test(preprocess.force_writes_with_the_warning 0 "wrote the package.*warning: written with --force: left eye" 60
         ${SCALP} preprocess --input ${BANGS} --up +X --front +Z --roots 500 --force --out ${PKG}/forced)
# The issue's case: the bangs CT head with no flags at all.
cli_test(preprocess.bangs_head_without_flags 0 "frame|wrote the package" 60
         ${SCALP} preprocess --input ${BANGS} --roots 500 --out ${PKG}/bangs)
# The frame: automatic by default, or given whole.
cli_test(inspect.automatic_frame 0 "frame: +automatic: mirror-symmetry plane.*confidence" 30 ${SCALP} inspect ${LPS})
cli_test(inspect.frame_from_matrix 0 "frame: +given: --frame-from" 30
         ${SCALP} inspect ${LPS} --frame-from "1,0,0, 0,0,1, 0,-1,0")
cli_test(inspect.frame_from_not_a_rotation 2 "not a rotation" 30 ${SCALP} inspect ${LPS} --frame-from "1,0,0,0,2,0,0,0,1")
cli_test(inspect.frame_from_wrong_count 2 "expected 9 \\(3x3\\) or 16" 30 ${SCALP} inspect ${LPS} --frame-from "1,0,0")
cli_test(inspect.sphere_falls_back_to_file_axes 0 "warning: .*orientation not found, the file's axes" 30
         ${SCALP} inspect ${BAD}/sphere_10m.obj)

# batch: one package per head, failures listed and never stopping the rest
# (exit 1), then resumed (the finished head skipped) and sharded.
cli_test(batch.first_run 1 "3 heads in this shard, 2 failed.*contact_sheet.png.*failed: missing_obj.*failed: sphere_10m_obj.*head_obj: ok" 120
         ${SCALP} batch ${BAD}/batch/heads.txt --out ${PKG}/batch --roots 2000)
cli_test(batch.resumed 1 "head_obj: done-earlier" 60 ${SCALP} batch ${BAD}/batch/heads.txt --out ${PKG}/batch --roots 2000 --no-sheet)
cli_test(batch.other_options_rerun 0 "1 heads in this shard, 0 failed.*head_obj: ok" 60
         ${SCALP} batch ${BAD}/batch/heads.txt --out ${PKG}/batch --roots 1000 --shard 1/3 --no-sheet)
cli_test(batch.bad_shard 2 "--shard '4/3'" 10 ${SCALP} batch ${BAD}/batch/heads.txt --out ${PKG}/batch --shard 4/3)
set_tests_properties(cli.batch.first_run cli.batch.resumed cli.batch.other_options_rerun cli.batch.bad_shard
                     PROPERTIES FIXTURES_REQUIRED bad_inputs RESOURCE_LOCK batch_packages)
set_tests_properties(cli.batch.resumed PROPERTIES DEPENDS cli.batch.first_run)
set_tests_properties(cli.batch.other_options_rerun PROPERTIES DEPENDS cli.batch.resumed)

# Grooms: the bangs head's package, a groom's binding report, a head turn
# exported as HAIR files and a USD stage that an outside reader (written from
# the formats' specs) finds equal to frames.bin bit for bit, and every bad
# groom refused in one line with exit 2 (under a 2 GiB address-space cap: a
# 10^9-strand header allocates nothing of its size).
cli_test(groom.bangs_package 0 "wrote the package" 60 ${SCALP} preprocess --input ${BANGS} --out ${PKG}/bangs)
set_tests_properties(cli.groom.bangs_package PROPERTIES FIXTURES_SETUP bangs_package)
set(BANGS_GROOM ${HAIRLOD_ASSETS_DEFAULT}/grooms/Bangs_100.hair)
cli_test(groom.report 0 "roots: [0-9]+ on the scalp.*[0-9]+ on the head.*[0-9]+ off.*100 kept" 20
         ${HAIRSIM} groom --package ${PKG}/bangs --groom ${BANGS_GROOM})
cli_test(groom.report_usc 0 "roots: [0-9]+ on the scalp.*100 kept" 20
         ${HAIRSIM} groom --package ${PKG}/bangs --groom ${PKG}/bad_grooms/good.data)
cli_test(groom.wrong_units 2 "off the head.*units" 20
         ${HAIRSIM} groom --package ${PKG}/bangs --groom ${BANGS_GROOM} --units m)
set_tests_properties(cli.groom.report cli.groom.wrong_units PROPERTIES FIXTURES_REQUIRED bangs_package)
foreach(scene bangs_turn bad_groom)
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/cli/scenes/${scene}.json.in ${PKG}/scenes/${scene}.json @ONLY)
endforeach()
cli_test(groom.turn_exported 0 "groom: 100 strands in the file.*exported 7 HAIR files and hair.usda" 60
         ${HAIRSIM} run --scene ${PKG}/scenes/bangs_turn.json --out ${PKG}/bangs_turn)
set_tests_properties(cli.groom.turn_exported PROPERTIES FIXTURES_REQUIRED bangs_package FIXTURES_SETUP bangs_turn)
add_test(NAME cli.groom.export_read_from_the_specs
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_groom_export.py ${PKG}/bangs_turn)
set_tests_properties(cli.groom.export_read_from_the_specs PROPERTIES FIXTURES_REQUIRED bangs_turn
                     PASS_REGULAR_EXPRESSION "ok: 7 HAIR files and 7 USD time samples")
add_test(NAME cli.make_bad_grooms COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/make_bad_grooms.py ${PKG}/bad_grooms ${BANGS_GROOM})
set_tests_properties(cli.make_bad_grooms PROPERTIES FIXTURES_SETUP bad_grooms)
set_tests_properties(cli.groom.report_usc PROPERTIES FIXTURES_REQUIRED "bangs_package;bad_grooms")
foreach(case
    "truncated.hair=truncated"
    "trailing.hair=trailing bytes"
    "nan.hair=not finite"
    "zero_strands.hair=0 strands"
    "billion.hair=1000000000 strands"
    "truncated.data=truncated"
    "trailing.data=after its last strand"
    "nan.data=not finite"
    "zero_strands.data=0 strands"
    "billion.data=1000000000 strands, more than"
    "not_a_groom.ply=not a groom format")
  string(REPLACE "=" ";" pair "${case}")
  list(GET pair 0 file)
  list(GET pair 1 message)
  cli_test(bad_groom.${file} 2 "${file}: .*${message}" 5
           sh -c "ulimit -v 2097152 && exec ${HAIRSIM} groom --package ${PKG}/bangs --groom ${PKG}/bad_grooms/${file}")
  set_tests_properties(cli.bad_groom.${file} PROPERTIES FIXTURES_REQUIRED "bangs_package;bad_grooms")
endforeach()
cli_test(bad_groom.in_a_scene 2 "truncated.hair: .*truncated" 20
         ${HAIRSIM} run --scene ${PKG}/scenes/bad_groom.json --out ${PKG}/bad_groom_run)
set_tests_properties(cli.bad_groom.in_a_scene PROPERTIES FIXTURES_REQUIRED "bangs_package;bad_grooms"
                     ENVIRONMENT "EXPECT_ABSENT=${PKG}/bad_groom_run/frames.json")

# Reliability (results/reliability/README.md): a blow-up stops the run naming where and why, and
# writes nothing; an interrupted preprocess or run (SIGINT, SIGTERM, SIGKILL, RLIMIT_FSIZE) leaves
# the previous output whole or none.
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/cli/scenes/blow_up.json.in ${PKG}/scenes/blow_up.json @ONLY)
cli_test(hairsim.blow_up_named 2 "blew up at frame [0-9]+: strand [0-9]+, mass [0-9]+ .*nothing was written.*spring limit sqrt\\(m / k\\).*time.substeps >= [0-9]+" 60
         ${HAIRSIM} run --scene ${PKG}/scenes/blow_up.json --out ${PKG}/run_blow_up)
set_tests_properties(cli.hairsim.blow_up_named PROPERTIES FIXTURES_REQUIRED synthetic_package
                     ENVIRONMENT "EXPECT_ABSENT=${PKG}/run_blow_up")
# ftl takes bending explicitly: past its limit the hair kinks into tangles with no other sign, so
# the run stops, naming the bending, the step and the substeps that would do, and writes nothing.
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/cli/scenes/stiff_bending.json.in ${PKG}/scenes/stiff_bending.json @ONLY)
cli_test(hairsim.ftl_stiff_bending_refused 2 "hair.bending_n_per_m 0.5 N/m is taken explicitly by the ftl integrator.*kinks.*time.substeps up by" 60
         ${HAIRSIM} run --scene ${PKG}/scenes/stiff_bending.json --out ${PKG}/run_stiff_bending)
set_tests_properties(cli.hairsim.ftl_stiff_bending_refused PROPERTIES FIXTURES_REQUIRED synthetic_package
                     ENVIRONMENT "EXPECT_ABSENT=${PKG}/run_stiff_bending")
# A scene that names only its hair and motion runs with the defaults (ftl, projection, swept): no
# mass ends a frame inside the head. The paper's contact response with its forces at their
# defaults (0) lets the hair sink in (1 954 of 2 340 masses in a 2 s run): the run says so and why.
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/cli/scenes/defaults_only.json.in ${PKG}/scenes/defaults_only.json @ONLY)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/cli/scenes/paper_contact.json.in ${PKG}/scenes/paper_contact.json @ONLY)
cli_test(hairsim.defaults_keep_hair_outside 0 "at most 0 masses beneath the head \\(0 frames with any." 60
         ${HAIRSIM} run --scene ${PKG}/scenes/defaults_only.json --out ${PKG}/run_defaults_only)
cli_test(hairsim.paper_contact_sinking_named 0
         "warning: up to [1-9][0-9]+ masses ended a frame beneath the head.*forces.contact: projection puts it back out" 60
         ${HAIRSIM} run --scene ${PKG}/scenes/paper_contact.json --out ${PKG}/run_paper_contact)
set_tests_properties(cli.hairsim.defaults_keep_hair_outside cli.hairsim.paper_contact_sinking_named
                     PROPERTIES FIXTURES_REQUIRED synthetic_package)
# Table 1's scene (the paper's 112-face scalp, collision with the scalp only) at 64 substeps: hair
# that enters the head where there is no scalp reaches under it from inside. The run says so, that
# none came through the scalp on its own, and the fix. With the whole head as the surface, the
# roots (up to 3.9 mm inside the head, under the coarse scalp's chords) are moved out onto it and no
# mass ends a frame beneath it (before: all 7 900, the strands grown inside). Both on one thread:
# their frames are the same on two, and one full ctest run failed the second once, not reproduced
# since (alone, under a busy core, and in a second full run), so its time is kept off the threads.
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/cli/scenes/scalp_only_entry.json.in ${PKG}/scenes/scalp_only_entry.json @ONLY)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/cli/scenes/coarse_scalp_head.json.in ${PKG}/scenes/coarse_scalp_head.json @ONLY)
cli_test(hairsim.scalp_only_entry_named 0
         "[1-9][0-9]* came in around its border, [0-9]+ after a parent, 0 through it.*came in around its open border and [0-9]+ were pulled through it by a parent already under it, none went through on its own: hair that enters the head where there is no scalp.*collision.surface: head keeps it out" 60
         ${HAIRSIM} run --scene ${PKG}/scenes/scalp_only_entry.json --out ${PKG}/run_scalp_only_entry)
cli_test(hairsim.coarse_scalp_roots_lifted_onto_the_head 0
         "at most 0 masses beneath the head \\(0 frames with any. 0 came in around its border, 0 after a parent, 0 through it.*100 of 100 roots lay inside the head by more than the skin" 60
         ${HAIRSIM} run --scene ${PKG}/scenes/coarse_scalp_head.json --out ${PKG}/run_coarse_scalp_head)
set_tests_properties(cli.hairsim.scalp_only_entry_named cli.hairsim.coarse_scalp_roots_lifted_onto_the_head
                     PROPERTIES FIXTURES_REQUIRED table1_package)
add_test(NAME cli.interrupted_writes_leave_the_previous_output
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_interrupted.py ${SCALP} ${HAIRSIM}
                 ${HAIRLOD_SYNTHETIC_HEAD} ${PKG}/interrupted)
set_tests_properties(cli.interrupted_writes_leave_the_previous_output PROPERTIES TIMEOUT 600)
