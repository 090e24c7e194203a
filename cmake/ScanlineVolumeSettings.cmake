# Each setting's range and default, read from the one table that the C++
# layers compile, Core/include/slv/Settings.h, for the files CMake generates
# (the ParaView XML). A line of the table reads
#   inline constexpr Setting<type> id{ "Name", lo, hi, default };
# and gives SCANLINE_SETTING_<Name>_MIN, _MAX and _DEFAULT, as written there.

function(scanline_read_settings header)
  file(STRINGS "${header}" lines REGEX "constexpr Setting<")
  set(names "")
  foreach(line IN LISTS lines)
    if(NOT line MATCHES
        "Setting<[a-z]+> [A-Za-z]+\\{ \"([A-Za-z]+)\", ([^,]+), ([^,]+), ([^ ]+) \\};")
      message(FATAL_ERROR "${header}: a setting not in the form CMake reads: ${line}")
    endif()
    set(SCANLINE_SETTING_${CMAKE_MATCH_1}_MIN "${CMAKE_MATCH_2}" PARENT_SCOPE)
    set(SCANLINE_SETTING_${CMAKE_MATCH_1}_MAX "${CMAKE_MATCH_3}" PARENT_SCOPE)
    set(SCANLINE_SETTING_${CMAKE_MATCH_1}_DEFAULT "${CMAKE_MATCH_4}" PARENT_SCOPE)
    list(APPEND names "${CMAKE_MATCH_1}")
  endforeach()
  if(NOT names)
    message(FATAL_ERROR "${header}: no settings found")
  endif()
  set(SCANLINE_SETTINGS "${names}" PARENT_SCOPE)
endfunction()

# configure_file(@ONLY) that refuses a @SCANLINE_SETTING_...@ the table
# does not define (configure_file would leave it empty).
function(scanline_configure_with_settings in out)
  file(READ "${in}" text)
  string(REGEX MATCHALL "@SCANLINE_SETTING_[A-Za-z]+_(MIN|MAX|DEFAULT)@" refs "${text}")
  foreach(ref IN LISTS refs)
    string(REPLACE "@" "" var "${ref}")
    if(NOT DEFINED ${var})
      message(FATAL_ERROR "${in}: ${ref} is not a setting of slv/Settings.h")
    endif()
  endforeach()
  configure_file("${in}" "${out}" @ONLY)
endfunction()
