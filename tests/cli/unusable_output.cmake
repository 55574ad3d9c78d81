# cmake -DCLI=<quadfault> -DMATRIX=<matrix.yaml> -DCATALOG=<dir> -DWORK=<scratch dir> -P unusable_output.cmake
# An output folder whose cells/ is a file: `matrix run` and `matrix merge` exit 2 naming the folder
# before any cell is flown or copied (it once escaped as exit 3, a filesystem error), and leave the
# folder as it was but for the run's lock file; `fly -o` leaves nothing but its trace.
include(${CMAKE_CURRENT_LIST_DIR}/run_cli.cmake)

function(expect_refused out_dir)  # the message, and nothing in out_dir but the file cells and the lock
  if(NOT output MATCHES "cannot create the cells folder '${out_dir}/cells': Not a directory")
    message(FATAL_ERROR "unexpected message:\n${output}")
  endif()
  file(GLOB_RECURSE written LIST_DIRECTORIES true RELATIVE ${out_dir} ${out_dir}/*)
  list(REMOVE_ITEM written cells .quadfault.lock)
  if(written)
    message(FATAL_ERROR "the refused command wrote into ${out_dir}: ${written}")
  endif()
endfunction()

file(REMOVE_RECURSE ${WORK})
file(WRITE ${WORK}/run/cells "")
quadfault(2 matrix run ${MATRIX} --catalog ${CATALOG} --out ${WORK}/run --no-resume)
expect_refused(${WORK}/run)

quadfault(0 matrix run ${MATRIX} --catalog ${CATALOG} --out ${WORK}/shard --shard 1/1)
file(WRITE ${WORK}/merged/cells "")
quadfault(2 matrix merge ${MATRIX} --catalog ${CATALOG} --out ${WORK}/merged ${WORK}/shard)
expect_refused(${WORK}/merged)

# A path through a symlink to nothing: refused before the flight, the link named (it flew, then
# failed as exit 3, "File exists").
file(MAKE_DIRECTORY ${WORK}/links)
file(CREATE_LINK ${WORK}/nowhere ${WORK}/links/dangling SYMBOLIC)
quadfault(2 fly -o ${WORK}/links/dangling/x.csv)
if(NOT output MATCHES "'${WORK}/links/dangling' is a symlink to '${WORK}/nowhere', which does not exist")
  message(FATAL_ERROR "unexpected message:\n${output}")
endif()

# The check before a flight tries a file in the folder and removes it: a written trace stands alone.
file(MAKE_DIRECTORY ${WORK}/fly)
quadfault(0 fly -o ${WORK}/fly/trace.csv)
file(GLOB left RELATIVE ${WORK}/fly ${WORK}/fly/* ${WORK}/fly/.*)
if(NOT left STREQUAL "trace.csv")
  message(FATAL_ERROR "fly -o left ${left} in ${WORK}/fly, expected trace.csv alone")
endif()

# A file where the run writes a folder, or a folder where it writes a file (OUT/report, OUT/summary.md,
# OUT/tracking/seeds.md, a shard's manifest): exit 2 naming it before any cell is flown, nothing
# written but the lock (it flew every cell, then failed as exit 3).
function(expect_collision out_dir entry why)
  if(NOT output MATCHES "'${out_dir}/${entry}' ${why}")
    message(FATAL_ERROR "unexpected message:\n${output}")
  endif()
  file(GLOB_RECURSE written LIST_DIRECTORIES true RELATIVE ${out_dir} ${out_dir}/*)
  get_filename_component(parent ${entry} DIRECTORY)  # tracking/ for tracking/seeds.md, made here
  list(REMOVE_ITEM written ${entry} ${parent} .quadfault.lock)
  if(written)
    message(FATAL_ERROR "the refused command wrote into ${out_dir}: ${written}")
  endif()
endfunction()
# A paper study with traces (report/), a sweep (robustness/), paired (tracking/): every folder.
file(WRITE ${WORK}/collide.yaml "name: collide\nscenarios: [fig7a]\ncontrollers: [dob]\npaired: true\n"
     "sweeps: [{parameter: duration_s, values: [20]}]\n")
file(WRITE ${WORK}/report-file/report "")
quadfault(2 matrix run ${WORK}/collide.yaml --out ${WORK}/report-file)
expect_collision(${WORK}/report-file report "is not a folder")
file(MAKE_DIRECTORY ${WORK}/summary-folder/summary.md)
quadfault(2 matrix run ${WORK}/collide.yaml --out ${WORK}/summary-folder)
expect_collision(${WORK}/summary-folder summary.md "is a folder, where a file is to be written")
file(MAKE_DIRECTORY ${WORK}/seeds-folder/tracking/seeds.md)
quadfault(2 matrix run ${WORK}/collide.yaml --out ${WORK}/seeds-folder)
expect_collision(${WORK}/seeds-folder tracking/seeds.md "is a folder, where a file is to be written")
file(MAKE_DIRECTORY ${WORK}/breaking-folder/robustness/breaking_points.csv)
quadfault(2 matrix run ${WORK}/collide.yaml --out ${WORK}/breaking-folder)
expect_collision(${WORK}/breaking-folder robustness/breaking_points.csv "is a folder, where a file is to be written")
# A folder the matrix does not write is left alone: no sweep and no tracking here.
foreach(name robustness tracking)
  file(WRITE ${WORK}/unwritten/${name} "notes")
endforeach()
quadfault(0 matrix run ${MATRIX} --catalog ${CATALOG} --out ${WORK}/unwritten)
foreach(name robustness tracking)
  file(READ ${WORK}/unwritten/${name} notes)
  if(NOT notes STREQUAL "notes")
    message(FATAL_ERROR "the run replaced ${WORK}/unwritten/${name}, which it does not write")
  endif()
endforeach()
file(MAKE_DIRECTORY ${WORK}/manifest-folder/shard-1-of-2.json)
quadfault(2 matrix run ${MATRIX} --catalog ${CATALOG} --out ${WORK}/manifest-folder --shard 1/2)
expect_collision(${WORK}/manifest-folder shard-1-of-2.json "is a folder, where a file is to be written")
file(MAKE_DIRECTORY ${WORK}/merged-index/index.md)
quadfault(2 matrix merge ${MATRIX} --catalog ${CATALOG} --out ${WORK}/merged-index ${WORK}/shard)
expect_collision(${WORK}/merged-index index.md "is a folder, where a file is to be written")

# The lock is not taken through a symlink (it created the link's target, outside --out) nor on a
# FIFO (which "locked" nothing): exit 2 naming the lock file, the target never created.
file(MAKE_DIRECTORY ${WORK}/lock-link)
file(CREATE_LINK ${WORK}/lock-target ${WORK}/lock-link/.quadfault.lock SYMBOLIC)
quadfault(2 matrix run ${MATRIX} --catalog ${CATALOG} --out ${WORK}/lock-link)
if(NOT output MATCHES "cannot create '${WORK}/lock-link/.quadfault.lock': Too many levels of symbolic links" OR
   EXISTS ${WORK}/lock-target)
  message(FATAL_ERROR "unexpected message, or the link's target was created:\n${output}")
endif()
file(MAKE_DIRECTORY ${WORK}/lock-fifo)
execute_process(COMMAND mkfifo ${WORK}/lock-fifo/.quadfault.lock RESULT_VARIABLE mkfifo_code)
if(NOT mkfifo_code EQUAL 0)
  message(FATAL_ERROR "mkfifo failed: ${mkfifo_code}")
endif()
quadfault(2 matrix run ${MATRIX} --catalog ${CATALOG} --out ${WORK}/lock-fifo)
if(NOT output MATCHES "'${WORK}/lock-fifo/.quadfault.lock' is not a regular file; remove it")
  message(FATAL_ERROR "unexpected message:\n${output}")
endif()
