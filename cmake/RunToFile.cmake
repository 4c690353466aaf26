# Script mode: runs EXE with ARGS (words separated by spaces) writing its stdout to OUT, failing
# (and removing OUT) on a non-zero exit; GZIP=1 then compresses OUT to OUT.gz (gzip -n: no name
# or time stamp, so the file is reproducible).
#   cmake -DEXE=... "-DARGS=completion bash" -DOUT=completion.bash [-DGZIP=1] -P RunToFile.cmake
separate_arguments(words UNIX_COMMAND "${ARGS}")
execute_process(COMMAND ${EXE} ${words} OUTPUT_FILE ${OUT} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  file(REMOVE ${OUT})
  message(FATAL_ERROR "${EXE} ${ARGS} failed (${rc})")
endif()
if(GZIP)
  execute_process(COMMAND gzip -9 -n -f ${OUT} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "gzip ${OUT} failed (${rc})")
  endif()
endif()
