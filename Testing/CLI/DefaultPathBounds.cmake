# Issue 10's bounds on the default path, on every shared real and QuadriFlow mesh: `run` as users
# run it (features cut at 35° and glued back, with its re-cut rounds, uncut fallback and
# inverted-element guard; the CLI's own ε = 0 and no time limit), then quadcheck.py compare and
# CheckRemeshBounds (the bounds, and the measured cause of every excused miss). The uncut path's
# bounds are RealMeshes' RemeshSharedMeshes tests.
# Every match at ε = 0 is solved to optimality (gargoyle 0.8 s, suzanne_subdiv_f8000 2.1 s),
# whereas ε = 0.05 with the 3 s limit of the other tests ran out of time on gargoyle (TimeLimit,
# its layout hence load-dependent: area p99/p1 14.6 or 40.3) and came within 0.8 s of it on
# suzanne_subdiv_f8000. On 23 of the 28 meshes ε = 0.05 gives the same figures as ε = 0 (its
# reduction removes nothing the optimum uses), so one run checks both; the tori's layouts differ,
# so they are checked at ε = 0.05 too (the *Epsilon005 tests below). The slowest run at ε = 0 is
# torus_f30000_s0 (~15 s idle: its uncut fallback's match, 18 s loaded).
add_executable(QuadLayoutCheckRemeshBounds CheckRemeshBounds.cxx)
target_link_libraries(QuadLayoutCheckRemeshBounds PRIVATE QuadLayout::Readers VTK::CommonCore
  VTK::CommonDataModel VTK::CommonExecutionModel VTK::FiltersVerdict VTK::IOXML)
# Listed, not globbed: without the shared folder the tests skip (or fail), they never vanish.
set(default_real
    crane_blub_quad crane_spot_quad osd_catmark_pawn osd_catmark_torus qex_botijo_miq
    qex_botijo_quadcover qex_bunny qex_duck_miq28 qex_duck_miq8 qex_fandisk qm_aquadom_quad
    qm_olympic qm_rockerarm quadriflow_gargoyle quadwild_joint quadwild_joint_fine
    quadwild_pattern_patch5)
set(default_quadriflow
    cylinder_f1500_s0 fandisk_like_f2000_s0 fandisk_like_f8000_s0 half_sphere_f2000_s0
    suzanne_noeyes_f2000_s0 suzanne_subdiv_f2000_s0 suzanne_subdiv_f500_s0 suzanne_subdiv_f8000_s0
    torus_f2000_s0 torus_f2000_s3 torus_f30000_s0)
# `run` of MESH with the options after INPUT (none: the CLI's defaults) into
# ${out}-TAG-MESH (fixture TAG-MESH; what it printed on stderr in run.log there), then
# quadcheck's compare and issue 10's bounds on its output: tests
# CLI.{Remesh,Quadcheck,Bounds}KIND.MESH.
function(quadlayout_bounds_run_test kind tag mesh input)
  set(dir "${out}-${tag}-${mesh}")
  quadlayout_cli_test(Remesh${kind}.${mesh} EXIT 0 CLEAN "${dir}" NEEDS "${input}"
    COMMAND ${cli} run "${input}" -o "${dir}" --no-picture ${ARGN} STDERR "${dir}/run.log"
    FILES "${dir}/remeshed.vtp" "${dir}/remeshed.obj")
  set_tests_properties(CLI.Remesh${kind}.${mesh} PROPERTIES FIXTURES_SETUP ${tag}-${mesh})
  quadlayout_cli_test(Quadcheck${kind}.${mesh} EXIT 0 NEEDS "${quadcheck}" "${input}"
    COMMAND "${QUADLAYOUT_CHECKER_PYTHON}" "${quadcheck}" compare "${input}" "${dir}/remeshed.obj"
    REGEX "RESULT: PASS")
  quadlayout_cli_test(Bounds${kind}.${mesh} EXIT 0 NEEDS "${input}"
    COMMAND $<TARGET_FILE:QuadLayoutCheckRemeshBounds> "${input}" "${dir}" REGEX "PASSED")
  set_tests_properties(CLI.Quadcheck${kind}.${mesh} CLI.Bounds${kind}.${mesh} PROPERTIES
    FIXTURES_REQUIRED ${tag}-${mesh})
endfunction ()
foreach (set IN ITEMS real quadriflow)
  foreach (mesh IN LISTS default_${set})
    quadlayout_bounds_run_test(Default default ${mesh}
      "${QUADLAYOUT_SHARED_DIR}/data/${set}/${mesh}.obj")
  endforeach ()
endforeach ()
# ε = 0.05 (the reduced port graph, 3 s limit) where its layout differs from ε = 0's: the tori
# meet the area bound there (torus_f2000_s0 3.44, torus_f30000_s0 4.38 against 6) and miss it at
# ε = 0 (CheckRemeshBounds' excuses say which patch and taper). Each matches within 0.3 s.
foreach (mesh IN ITEMS torus_f2000_s0 torus_f2000_s3 torus_f30000_s0)
  quadlayout_bounds_run_test(Epsilon005 epsilon005 ${mesh}
    "${QUADLAYOUT_SHARED_DIR}/data/quadriflow/${mesh}.obj" --epsilon 0.05 --time-limit 3)
endforeach ()
# Issue 15's criterion on the default-path run of MESH: at least MINIMUM of its input's
# sharp-edge samples kept (CLI.SharpEdgesKeptDefault.MESH).
function(quadlayout_default_kept_test mesh minimum)
  if (mesh IN_LIST default_real)
    set(input "${shared_real}/${mesh}.obj")
  else ()
    set(input "${QUADLAYOUT_SHARED_DIR}/data/quadriflow/${mesh}.obj")
  endif ()
  quadlayout_cli_test(SharpEdgesKeptDefault.${mesh} EXIT 0 NEEDS "${input}"
    COMMAND "${QUADLAYOUT_CHECKER_PYTHON}" "${sharp_kept}" "${input}"
      "${out}-default-${mesh}/remeshed.obj" --min ${minimum}
    REGEX "kept: [0-9]+")
  set_tests_properties(CLI.SharpEdgesKeptDefault.${mesh} PROPERTIES
    FIXTURES_REQUIRED default-${mesh})
endfunction ()
# crane_blub_quad at the true defaults (ε = 0): its glued remesh (98.9 % kept) had 23 poor
# elements (scaled Jacobian < 0.2: 0.33 % against the input's 0 + 0.2 %), rows of skewed quads in
# two mirrored patches, so run took the uncut layout (10.8 % kept). Cut again without the feature
# edges of the input faces nearest to them (17 edges), the glued remesh met every bound (poor
# 0.19 %) and kept 84.0 %. Those rows were 1 x 25 strips between a crease and a cut curve over
# edges below 35°, both sides pinned at the input's vertices; the glue's points on curve edges
# that are not sharp now slide along their curve, and the glued remesh meets every bound itself
# (12 poor, 0.17 %): 347 of 351 samples kept (98.9 %: one on the edge 4168-4171 the least-conflict
# re-cut leaves uncut, three on the crease edges 1066-4186 and 1740-6925, 36.0° and 43.1°, still
# blunt after CreaseSharpening's allowances); with the moves beyond them held to the mesh's spread
# (CreaseSharpening.h) 350 (99.7 %), every bound met with the same figures; with a skip's cost up
# to 12 (FeatureGlue.h's setPieceCosts) the re-cut's counts keep 4168-4171 too: 351 (100 %).
quadlayout_default_kept_test(crane_blub_quad 0.99)
# Issue 15's criterion on the same default-path runs, on every mesh with sharp edges that keeps
# >= 99 % of their samples and no other test asserts it there (the CAD meshes' own runs:
# RemeshFeatures*). qex_bunny: 97.4 % while its chords took fewer segments than edges on 13 curved
# crease pieces (a skip cost 4), 99.0 % at 6 on its layout of 281 patches, 98.4 % on that of 287
# (the matching's probing, issue 13, picks another optimum of the same objective 878); with a
# skip's cost graded by how far it cuts the crease (FeatureGlue.h's setPieceCosts) 99.4 %.
# suzanne_subdiv_f2000_s0 99.3 % (CLI.RemeshFeaturesGlued's comment says what it loses);
# torus_f30000_s0, whose 30 samples lie on the noise fold its excuse in CheckRemeshBounds.cxx
# names, 90.0 % while a skip cost at most 8, 100 % at most 12. crane_spot_quad 98.4 % (360 of
# 366) while the sizing split into two rows the input quads bent 51° between their triangles
# beside its two one-edge creases of 35.03° (OBJ vertices 759-762, 1888-1889: any narrower row
# of those bilinear quads is flatter than 35°), 100 % with their chords wanted at their one
# edge (FeatureGlue.h's arcsAcrossCreaseQuads, RemeshOptions::maximumHeldChordElements).
foreach (mesh IN ITEMS crane_spot_quad osd_catmark_pawn osd_catmark_torus qex_botijo_miq
    qex_botijo_quadcover qex_bunny qex_duck_miq28 qex_duck_miq8 qm_olympic quadriflow_gargoyle
    cylinder_f1500_s0 fandisk_like_f2000_s0 fandisk_like_f8000_s0 suzanne_noeyes_f2000_s0
    suzanne_subdiv_f500_s0 suzanne_subdiv_f8000_s0 suzanne_subdiv_f2000_s0 torus_f30000_s0)
  quadlayout_default_kept_test(${mesh} 0.99)
endforeach ()
# Test CLI.KIND.NAME of the default-path run of MESH (SET/NAME, CLI.RemeshDefault.NAME):
# `script` (in this folder) given the ARGN arguments, in which @DIR@ stands for that run's output
# folder, must print RESULT: PASS.
function(quadlayout_default_run_check kind mesh script)
  get_filename_component(name "${mesh}" NAME)
  set(input "${QUADLAYOUT_SHARED_DIR}/data/${mesh}.obj")
  set(dir "${out}-default-${name}")
  string(REPLACE "@DIR@" "${dir}" arguments "${ARGN}")
  quadlayout_cli_test(${kind}.${name} EXIT 0 NEEDS "${input}"
    COMMAND "${QUADLAYOUT_CHECKER_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/${script}" ${arguments}
    REGEX "RESULT: PASS")
  set_tests_properties(CLI.${kind}.${name} PROPERTIES FIXTURES_REQUIRED default-${name})
endfunction ()
# run's choice between remesh candidates is graded (RemeshGrade): what it keeps grades no worse
# than any candidate it printed, by the grade recomputed from stats.json. torus_f30000_s0 tries
# five (glued, cut again without its fold, uncut, curved creases by the sizing, points on smooth
# curve edges pinned: factors 6.04, 136, 63 800, 16.2, 6.74 with a curved crease's skip costing
# at most 12), where the count of missed bounds kept the fold's re-cut (fewer inverted, but area
# p99/p1 509: a factor 136 against the glued remesh's 6.04); quadriflow_gargoyle two (its fold's
# re-cut meets every bound).
# Read from the default-path runs (CLI.RemeshDefault.MESH: its run.log and stats.json), not a
# run of its own.
foreach (mesh IN ITEMS quadriflow/torus_f30000_s0 real/quadriflow_gargoyle)
  quadlayout_default_run_check(GradedChoice ${mesh} check_graded_choice.py "@DIR@/run.log" "@DIR@")
endforeach ()
# A candidate that grades worse gives way to the kept one's stages and remesh put back, not made
# again (RemeshSnapshot): the figures of the stages before the remesh in stats.json must be those
# of the layout the remesh was made from. torus_f30000_s0 restores after its re-cut, its uncut
# layout and both glue variants; qex_botijo_miq after a variant and its uncut layout.
foreach (mesh IN ITEMS quadriflow/torus_f30000_s0 real/qex_botijo_miq)
  quadlayout_default_run_check(StagesAgree ${mesh} check_stages_agree.py "@DIR@")
endforeach ()
