# Makes what the CLI regression tests need that cannot be committed or must be made fresh:
# FIFOs, symlinks, variants of the cylinder set, a trained model, a mirror of the MakeHuman
# data with hostile targets. Run once before those tests (the CTest fixture "cli"):
#   cmake -DCLI=<mensura-cli> -DWORK=<folder> -DDATA=<tests/data> -DSHARED=<shared data> -P ...
# WORK is emptied first. The committed corpus is tests/data/hostile/ (tools/hostile-corpus.py).
cmake_minimum_required(VERSION 3.25)

file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(cylinders "${DATA}/sets/cylinders")
set(hostile "${DATA}/hostile")

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "${ARGN}: ${result}\n${out}${err}")
  endif()
endfunction()

function(fifo path)
  get_filename_component(folder "${path}" DIRECTORY)
  file(MAKE_DIRECTORY "${folder}")
  run(mkfifo "${path}")
endfunction()

# set_variant(<name> <subjects JSON> [MEASUREMENTS <file>]): the cylinders' template and
# measurements with the given subject list; every subject mesh of the cylinders is copied.
function(set_variant name subjects)
  cmake_parse_arguments(ARG "" "MEASUREMENTS" "" ${ARGN})
  set(dir "${WORK}/sets/${name}")
  file(MAKE_DIRECTORY "${dir}/subjects")
  file(COPY "${cylinders}/template.obj" DESTINATION "${dir}")
  file(COPY "${cylinders}/subjects/" DESTINATION "${dir}/subjects")
  if(ARG_MEASUREMENTS)
    file(COPY_FILE "${ARG_MEASUREMENTS}" "${dir}/measurements.json")
  else()
    file(COPY "${cylinders}/measurements.json" DESTINATION "${dir}")
  endif()
  file(WRITE "${dir}/manifest.json" "{\"format\": \"mensura-training-set\", \"version\": 1,
 \"name\": \"Cylinders ${name}\", \"units\": \"mm\", \"up\": \"y\", \"front\": \"z\",
 \"template\": \"template.obj\", \"measurements\": \"measurements.json\",
 \"subjects\": [${subjects}]}\n")
endfunction()

set(three [=[{"id": "c1", "mesh": "subjects/c1.ply"}, {"id": "c2", "mesh": "subjects/c2.ply"},
 {"id": "c3", "mesh": "subjects/c3.obj"}]=])

# FIFOs where files are read: a mesh, a model, a CSV, a set's subject, a MakeHuman base mesh.
fifo("${WORK}/fifo.obj")
fifo("${WORK}/fifo.mensura-model")
fifo("${WORK}/fifo.csv")
set_variant(fifo-subject "${three}")
file(REMOVE "${WORK}/sets/fifo-subject/subjects/c2.ply")
fifo("${WORK}/sets/fifo-subject/subjects/c2.ply")
fifo("${WORK}/makehuman-fifo/base.obj")

# Two subjects sharing one mesh through a symlink; an id with a line break.
set_variant(shared-mesh "${three}")
file(REMOVE "${WORK}/sets/shared-mesh/subjects/c2.ply")
file(CREATE_LINK c1.ply "${WORK}/sets/shared-mesh/subjects/c2.ply" SYMBOLIC)
set_variant(newline-id [=[{"id": "c\n1", "mesh": "subjects/c1.ply"},
 {"id": "c2", "mesh": "subjects/c2.ply"}]=])

# Sets no model can be trained on: no subject, one, identical ones, no measurements.
set_variant(zero-subjects "")
set_variant(one-subject [=[{"id": "c1", "mesh": "subjects/c1.ply"}]=])
set_variant(identical-subjects [=[{"id": "c1", "mesh": "subjects/c1.ply"},
 {"id": "twin", "mesh": "subjects/twin.ply"}]=])
file(COPY_FILE "${WORK}/sets/identical-subjects/subjects/c1.ply"
     "${WORK}/sets/identical-subjects/subjects/twin.ply")
file(WRITE "${WORK}/no-measurements.json" [=[{"format": "mensura-measurements", "version": 1,
 "landmarks": {}, "parts": {}, "measurements": []}
]=])
set_variant(no-measurements "${three}" MEASUREMENTS "${WORK}/no-measurements.json")

# A set whose folder holds a link named like a model to its own manifest.
set_variant(train-into-self "${three}")
file(CREATE_LINK manifest.json "${WORK}/sets/train-into-self/manifest.mensura-model" SYMBOLIC)

# The model of the cylinders, for predict.
run("${CLI}" train --set "${cylinders}" --out "${WORK}/cylinders.mensura-model" --quiet)

# A folder that holds something else than a set, and a file where a folder would go.
file(WRITE "${WORK}/not-a-set/notes.txt" "a user's notes\n")
file(WRITE "${WORK}/a-file" "a file, not a folder\n")

# A stale temporary file beside a target, of a writer that is gone (no process has this id:
# Linux's process ids stay below 2^22).
file(WRITE "${WORK}/stale/.body.ply.tmp-999999999-12345" "half a body")

# MakeHuman mirrors (only with the shared data): the data linked, and the macro targets
# shadowed by a hostile ".target" (read before ".target.gz").
set(shared_targets "${SHARED}/makehuman/targets")
if(EXISTS "${SHARED}/makehuman/base.obj")
  # The hostile targets, made here rather than kept in the repository: an offset that
  # overflows float, and 20 MB of spaces gzipped to a few kB (a bomb).
  file(WRITE "${WORK}/offset-1e300.target" "# a hostile target\n0 1e300 0 0\n")
  string(REPEAT " " 20000000 spaces)
  file(WRITE "${WORK}/bomb.target" "${spaces}")
  unset(spaces)
  file(ARCHIVE_CREATE OUTPUT "${WORK}/bomb.target.gz" PATHS "${WORK}/bomb.target"
       FORMAT raw COMPRESSION GZip COMPRESSION_LEVEL 9)
  file(REMOVE "${WORK}/bomb.target")
  file(GLOB_RECURSE macros RELATIVE "${shared_targets}" "${shared_targets}/macrodetails/*.target.gz")
  file(GLOB others RELATIVE "${shared_targets}" "${shared_targets}/*")
  list(REMOVE_ITEM others macrodetails)
  set(fifos "")
  foreach(kind offset-1e300 bomb fifo-target)
    set(mirror "${WORK}/makehuman-${kind}")
    file(MAKE_DIRECTORY "${mirror}/targets")
    foreach(entry base.obj modifiers mesh_metadata)
      if(EXISTS "${SHARED}/makehuman/${entry}")
        file(CREATE_LINK "${SHARED}/makehuman/${entry}" "${mirror}/${entry}" SYMBOLIC)
      endif()
    endforeach()
    foreach(folder IN LISTS others)
      file(CREATE_LINK "${shared_targets}/${folder}" "${mirror}/targets/${folder}" SYMBOLIC)
    endforeach()
    foreach(target IN LISTS macros)
      get_filename_component(folder "${mirror}/targets/${target}" DIRECTORY)
      file(MAKE_DIRECTORY "${folder}")
      file(CREATE_LINK "${shared_targets}/${target}" "${mirror}/targets/${target}" SYMBOLIC)
      string(REGEX REPLACE "\\.gz$" "" shadow "${mirror}/targets/${target}")
      if(kind STREQUAL "offset-1e300")
        file(COPY_FILE "${WORK}/offset-1e300.target" "${shadow}")
      elseif(kind STREQUAL "bomb")
        file(COPY_FILE "${WORK}/bomb.target.gz" "${shadow}")
      else()
        list(APPEND fifos "${shadow}")
      endif()
    endforeach()
  endforeach()
  run(mkfifo ${fifos}) # one process for all
endif()
message("fixtures in ${WORK}")
