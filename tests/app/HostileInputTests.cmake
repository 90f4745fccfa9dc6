# The failures of a hostile-input campaign, each a test of the real binaries (mensura_cli_test in
# this folder's CMakeLists.txt). Committed inputs: tests/data/hostile/ (tools/hostile-corpus.py);
# FIFOs, links and set variants: ${W}, made by HostileFixtures.cmake. docs/testing.md lists them.
# A ';' in a regular expression is written '.': CMake would split the argument there.
set(W "${MENSURA_CLI_WORK}")
set(H "${MENSURA_HOSTILE}")
set(sets "${MENSURA_TEST_DATA_DIR}/sets")
set(model "${W}/cylinders.mensura-model")
set(stature "${H}/targets/stature.json")
set(makehuman "${MENSURA_SHARED_DATA_DIR}/makehuman/base.obj")

# ---- Crashes ---------------------------------------------------------------------------------
mensura_cli_test(render-other-topology WILL_FAIL
  ARGS render --mesh ${MENSURA_TEST_DATA_DIR}/mesh/cube-quads.obj --set ${sets}/cylinders
       --overlays --out ${W}/render-topology.png
  REGEXP "cube-quads.obj: has 8 vertices, the template \\(the template of [^)]*\\) has 62"
  ABSENT ${W}/render-topology.png)
mensura_cli_test(render-no-display WILL_FAIL ENV --unset=DISPLAY
  ARGS render --mesh ${MENSURA_TEST_DATA_DIR}/mesh/cube-quads.obj --out ${W}/no-display.png
  REGEXP "mensura-cli render: error: no X display: DISPLAY is not set")
mensura_cli_test(render-unreachable-display WILL_FAIL ENV DISPLAY=:9999
  ARGS render --mesh ${MENSURA_TEST_DATA_DIR}/mesh/cube-quads.obj --out ${W}/no-display.png
  REGEXP "cannot connect to the X display \":9999\"")
set(views "front")
foreach(i RANGE 89)
  string(APPEND views ",front")
endforeach()
mensura_cli_test(render-too-many-tiles WILL_FAIL EXIT 2
  ARGS render --mesh ${MENSURA_TEST_DATA_DIR}/mesh/cube-quads.obj --view ${views}
       --out ${W}/tiles.png
  REGEXP "91 tiles \\(1 mesh x 91 views\\), more than the limit of 64")
mensura_cli_test(render-too-many-pixels WILL_FAIL EXIT 2
  ARGS render --mesh ${MENSURA_TEST_DATA_DIR}/mesh/cube-quads.obj --view front,side,back,top
       --size 8000x8000 --out ${W}/tiles.png
  REGEXP "the picture would have 4 tiles of 8000x8000 pixels, more than the limit of 100 million")
set(views64 "front")
foreach(i RANGE 62)
  string(APPEND views64 ",side")
endforeach()
mensura_cli_test(render-64-tiles-in-one-window DISPLAY # a window each ran Xvfb out at ~75
  ARGS render --mesh ${sets}/cylinders/subjects/c1.ply --view ${views64} --size 16x16
       --out ${W}/render-64.png
  REGEXP "wrote .*render-64.png \\(1024x16\\)")
mensura_cli_test(render-a-body DISPLAY
  ARGS render --mesh ${sets}/cylinders/subjects/c1.ply --set ${sets}/cylinders --overlays
       --view front,side --size 64x96 --out ${W}/render.png
  REGEXP "wrote .*render.png \\(128x96\\)" EXISTS ${W}/render.png)

# ---- Hangs -----------------------------------------------------------------------------------
set(fifo "is a FIFO \\(named pipe\\), not a regular file")
mensura_cli_test(fifo-mesh WILL_FAIL TIMEOUT 20
  ARGS measure --mesh ${W}/fifo.obj --circumference 0,0,0,0,1,0 REGEXP "fifo.obj: ${fifo}")
mensura_cli_test(fifo-model WILL_FAIL TIMEOUT 20
  ARGS predict --model ${W}/fifo.mensura-model --measurements ${stature} --out ${W}/b.ply
  REGEXP "fifo.mensura-model: ${fifo}")
mensura_cli_test(fifo-csv WILL_FAIL TIMEOUT 20
  ARGS predict --model ${model} --csv ${W}/fifo.csv --row 1 --out ${W}/b.ply
  REGEXP "fifo.csv: ${fifo}")
mensura_cli_test(fifo-subject-train WILL_FAIL TIMEOUT 20
  ARGS train --set ${W}/sets/fifo-subject --out ${W}/fifo-subject.mensura-model
  REGEXP "subjects/c2.ply: ${fifo}")
mensura_cli_test(fifo-subject-eval WILL_FAIL TIMEOUT 20
  ARGS eval --set ${W}/sets/fifo-subject --quiet REGEXP "subjects/c2.ply: ${fifo}")
mensura_cli_test(fifo-subject-designer WILL_FAIL DISPLAY TIMEOUT 30 PROGRAM mensura
  ENV XDG_CACHE_HOME=${W}/designer-cache XDG_CONFIG_HOME=${W}/designer-config
  ARGS --set ${W}/sets/fifo-subject --quit REGEXP "mensura: .*subjects/c2.ply: ${fifo}")
mensura_cli_test(fifo-makehuman-base WILL_FAIL TIMEOUT 20
  ARGS import-makehuman --data ${W}/makehuman-fifo --out ${W}/mh-fifo --subjects 1
  REGEXP "makehuman-fifo/base.obj: ${fifo}")
mensura_cli_test(fifo-makehuman-target WILL_FAIL TIMEOUT 60 REQUIRES ${makehuman}
  ARGS import-makehuman --data ${W}/makehuman-fifo-target --out ${W}/mh-fifo-target
       --subjects 1 --no-detail
  REGEXP "macrodetails/[^ ]*\\.target: ${fifo}")
mensura_cli_test(predict-s-limit WILL_FAIL EXIT 2 TIMEOUT 20
  ARGS predict --model ${model} --measurements ${stature} --out ${W}/b.ply --s 1000000000
  REGEXP "--s must be a whole number from 1 to 100, not '1000000000'")

# ---- Data lost or left inconsistent ------------------------------------------------------------
set(collide "${W}/bodies-collide")
mensura_cli_test(predict-colliding-ids
  ARGS predict --model ${model} --csv ${H}/csv/colliding-ids.csv --all --out-dir ${collide}
       --threads 2
  REGEXP "wrote 6 bodies.*2 row\\(s\\) have a subject id that gives the file name of an earlier row"
  EXISTS ${collide}/a_b.ply ${collide}/a_b-2.ply ${collide}/row-3.ply ${collide}/row-4.ply
         ${collide}/row-5.ply ${collide}/A_B-3.ply)
mensura_cli_test(train-into-its-manifest WILL_FAIL EXIT 2
  ARGS train --set ${W}/sets/train-into-self --out ${W}/sets/train-into-self/manifest.json
  REGEXP "--out must end in .mensura-model, not '.*manifest.json'")
mensura_cli_test(train-into-a-link-to-its-manifest WILL_FAIL EXIT 2
  ARGS train --set ${W}/sets/train-into-self
       --out ${W}/sets/train-into-self/manifest.mensura-model
  REGEXP "is the manifest of the training set")
mensura_cli_test(synth-over-other-files WILL_FAIL TIMEOUT 20
  ARGS synth --out ${W}/not-a-set --subjects 2 --resolution low
  REGEXP "not-a-set: holds files that are not part of a training set \\(.*notes.txt\\)"
  EXISTS ${W}/not-a-set/notes.txt)
mensura_cli_test(stale-temporary-removed
  ARGS predict --model ${model} --measurements ${stature} --out ${W}/stale/body.ply --quiet
  EXISTS ${W}/stale/body.ply ABSENT ${W}/stale/.body.ply.tmp-999999999-12345)

# ---- Silent acceptance -----------------------------------------------------------------------
set(columns "no column holds a measurement of this model")
mensura_cli_test(csv-semicolons WILL_FAIL
  ARGS predict --model ${model} --csv ${H}/csv/semicolons.csv --row 1 --out ${W}/b.ply
  REGEXP "${columns} \\(the header has 'subjectid.stature'. it is one column: are the cells separated by '.' instead of commas\\?\\). expected one or more of the ANSUR II columns: stature")
mensura_cli_test(csv-no-header WILL_FAIL
  ARGS predict --model ${model} --csv ${H}/csv/no-header.csv --all --out-dir ${W}/no-header
  REGEXP "no-header.csv:1: ${columns} .*looks like data")
mensura_cli_test(csv-other-population WILL_FAIL
  ARGS predict --model ${model} --csv ${H}/csv/other-population.csv --all
       --out-dir ${W}/other-population
  REGEXP "${columns} \\(the header has 'id', 'height_cm', 'weight_kg'\\). expected one or more of the ANSUR II columns: stature")
mensura_cli_test(obj-non-manifold-warning
  ARGS measure --mesh ${MENSURA_TEST_DATA_DIR}/mesh/non-manifold.obj
       --circumference 0.2,0.2,0.2,0,0,1
  REGEXP "mensura-cli measure: warning: .*non-manifold.obj: 1 non-manifold edge\\(s\\), used by more than two faces. the first joins vertices 1 and 2")
mensura_cli_test(stl-binary-count-low WILL_FAIL
  ARGS measure --mesh ${H}/mesh/stl-binary-count-low.stl --circumference 0.5,0.5,0.5,0,0,1
  REGEXP "the header announces 11 triangles \\(634 bytes\\), but the file has 684 bytes, room for 12 triangles")
mensura_cli_test(ply-version-2 WILL_FAIL
  ARGS measure --mesh ${H}/mesh/ply-version-2.ply --circumference 0.5,0.5,0.5,0,0,1
  REGEXP "ply-version-2.ply:2: PLY version '2.0' is not supported")
mensura_cli_test(ply-duplicate-property WILL_FAIL
  ARGS measure --mesh ${H}/mesh/ply-duplicate-property.ply --circumference 0.5,0.5,0.5,0,0,1
  REGEXP "ply-duplicate-property.ply:7: property 'x' is declared twice in element 'vertex'")
mensura_cli_test(stl-ascii-garbage WILL_FAIL
  ARGS measure --mesh ${H}/mesh/stl-ascii-garbage-keywords.stl --circumference 0.5,0.5,0.5,0,0,1
  REGEXP "stl-ascii-garbage-keywords.stl:3: expected 'outer loop', found 'outer banana'")
mensura_cli_test(set-shared-mesh-link WILL_FAIL
  ARGS train --set ${W}/sets/shared-mesh --out ${W}/shared.mensura-model
  REGEXP "shared-mesh/manifest.json: subjects\\[1\\] \\([^)]*c2.ply\\) is the same file as the mesh of subjects\\[0\\]")
mensura_cli_test(set-newline-id WILL_FAIL
  ARGS train --set ${W}/sets/newline-id --out ${W}/newline.mensura-model
  REGEXP "manifest.json:[0-9]+: \"subjects\\[0\\]\\.id\" contains a control character")
mensura_cli_test(designer-set-and-model WILL_FAIL EXIT 2 PROGRAM mensura
  ARGS --set ${sets}/cylinders --model ${model}
  REGEXP "mensura: give either --set DIR or --model FILE, not both")
mensura_cli_test(makehuman-gzip-bomb WILL_FAIL TIMEOUT 30 REQUIRES ${makehuman}
  ARGS import-makehuman --data ${W}/makehuman-bomb --out ${W}/mh-bomb --subjects 1 --no-detail
  REGEXP "\\.target: too large: decompresses to more than [0-9]+ bytes from [0-9]+ ")

# ---- Unclear messages --------------------------------------------------------------------------
mensura_cli_test(ply-vertex-count-low-ascii WILL_FAIL
  ARGS measure --mesh ${H}/mesh/ply-vertex-count-low-ascii.ply --circumference 0.5,0.5,0.5,0,0,1
  REGEXP "ply-vertex-count-low-ascii.ply:3: the header announces 4 vertices \\(line 3\\), but 8 lines of vertex data follow it")
mensura_cli_test(ply-vertex-count-low-binary WILL_FAIL
  ARGS measure --mesh ${H}/mesh/ply-vertex-count-low-binary.ply --circumference 0.5,0.5,0.5,0,0,1
  REGEXP "the header announces 4 vertices \\(line 3\\), but the data's 252 bytes hold 8 vertices and 12 triangles")
mensura_cli_test(ply-wrong-byte-order WILL_FAIL
  ARGS measure --mesh ${H}/mesh/ply-wrong-byte-order.ply --circumference 0.5,0.5,0.5,0,0,1
  REGEXP "the data is in the other byte order than the header's 'format binary_little_endian' says")
mensura_cli_test(obj-cr-only WILL_FAIL
  ARGS measure --mesh ${H}/mesh/obj-cr-only.obj --circumference 0.5,0.5,0.5,0,0,1
  REGEXP "obj-cr-only.obj: ends its lines with a carriage return alone \\(classic Mac OS\\)")
mensura_cli_test(off-without-keyword
  ARGS measure --mesh ${H}/mesh/off-no-keyword.off --circumference 0.5,0.5,0.5,0,0,1
  REGEXP "circumference +4\\.000")
mensura_cli_test(off-huge-count WILL_FAIL
  ARGS measure --mesh ${H}/mesh/off-huge-count.off --circumference 0.5,0.5,0.5,0,0,1
  REGEXP "off-huge-count.off:2: too large: 99999999999999999999999 faces, limit 10000000")
mensura_cli_test(csv-utf16 WILL_FAIL
  ARGS predict --model ${model} --csv ${H}/csv/utf16.csv --row 1 --out ${W}/b.ply
  REGEXP "utf16.csv: is UTF-16 text. save it as UTF-8 CSV")
mensura_cli_test(csv-nul-byte WILL_FAIL
  ARGS predict --model ${model} --csv ${H}/csv/nul-byte.csv --row 1 --out ${W}/b.ply
  REGEXP "nul-byte.csv:2: has a NUL byte \\(byte 22\\): not a text CSV file\n")
mensura_cli_test(makehuman-offset-overflow WILL_FAIL TIMEOUT 30 REQUIRES ${makehuman}
  ARGS import-makehuman --data ${W}/makehuman-offset-1e300 --out ${W}/mh-1e300 --subjects 1
       --no-detail
  REGEXP "\\.target:2: offset '1e300' is out of range")
foreach(set zero-subjects one-subject)
  mensura_cli_test(set-${set} WILL_FAIL
    ARGS train --set ${W}/sets/${set} --out ${W}/${set}.mensura-model
    REGEXP "sets/${set}/manifest.json: a model needs at least two training subjects")
endforeach()
mensura_cli_test(set-identical-subjects WILL_FAIL
  ARGS train --set ${W}/sets/identical-subjects --out ${W}/identical.mensura-model
  REGEXP "sets/identical-subjects/manifest.json: .*identical")
mensura_cli_test(set-no-measurements WILL_FAIL
  ARGS train --set ${W}/sets/no-measurements --out ${W}/no-measurements.mensura-model
  REGEXP "sets/no-measurements/(manifest|measurements).json: .*no measurements")
mensura_cli_test(synth-subjects-limit WILL_FAIL EXIT 2
  ARGS synth --out ${W}/synth-huge --subjects 2000000000
  REGEXP "--subjects must be a whole number from 1 to 20000, not '2000000000'")
mensura_cli_test(predict-threads-limit WILL_FAIL EXIT 2
  ARGS predict --model ${model} --csv ${H}/csv/colliding-ids.csv --all --out-dir ${W}/threads
       --threads 100000
  REGEXP "--threads must be a whole number from 0 to 256, not '100000'")
mensura_cli_test(synth-unwritable-first WILL_FAIL TIMEOUT 20
  ARGS synth --out ${W}/a-file/set --subjects 20000
  REGEXP "a-file/set: cannot create the folder .*a-file")

# ---- The parameter vocabulary, through the other commands that read it --------------------------
mensura_cli_test(bench-parameter-limit WILL_FAIL EXIT 2
  ARGS bench --suite pipeline --model ${model} --lambda 1
  REGEXP "--lambda must be from 0 to 0.99, not '1'")
mensura_cli_test(eval-method-vocabulary WILL_FAIL EXIT 2
  ARGS eval --set ${sets}/cylinders --methods fa,gradient
  REGEXP "method 'gradient' is not sgplvm, fa, pca or full")

# ---- --seed and --sex, one reading for every command (app/mensura-cli/CommonOptions) -------------
mensura_cli_test(synth-sex-vocabulary WILL_FAIL EXIT 2
  ARGS synth --out ${W}/synth-robot --sex robot
  REGEXP "--sex must be female, male or mixed, not 'robot'" ABSENT ${W}/synth-robot)
mensura_cli_test(import-makehuman-sex-vocabulary WILL_FAIL EXIT 2
  ARGS import-makehuman --data ${W}/nowhere --out ${W}/mh-robot --sex Male
  REGEXP "--sex must be female, male or mixed, not 'Male'")
mensura_cli_test(synth-seed-limit WILL_FAIL EXIT 2
  ARGS synth --out ${W}/synth-seed --seed 1.5
  REGEXP "--seed must be a whole number from 0 to 9e15" ABSENT ${W}/synth-seed)
mensura_cli_test(import-makehuman-seed-limit WILL_FAIL EXIT 2
  ARGS import-makehuman --data ${W}/nowhere --out ${W}/mh-seed --seed 1e16
  REGEXP "--seed must be a whole number from 0 to 9e15")
mensura_cli_test(eval-seed-limit WILL_FAIL EXIT 2
  ARGS eval --set ${sets}/cylinders --seed -1
  REGEXP "--seed must be a whole number from 0 to 9e15")
