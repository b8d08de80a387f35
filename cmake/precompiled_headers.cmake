# The standard-library and Eigen headers that nearly every file of the project includes (Eigen through
# core/math.h), precompiled once per target instead of parsed again in each file: the parse was about
# half of a typical file's compile time. SI_PCH=OFF builds without them (e.g. to check that each file
# includes what it uses). The code generated is the same either way.
option(SI_PCH "Precompile the common standard and Eigen headers per target" ON)
if(SI_PCH)
  target_precompile_headers(si_options INTERFACE
    <algorithm> <array> <cmath> <cstdint> <cstdio> <functional> <map> <memory> <optional> <set> <sstream>
    <string> <string_view> <unordered_map> <utility> <variant> <vector>
    <Eigen/Core> <Eigen/Geometry>)
endif()

# A target of one source file gains nothing from a header precompiled for it alone.
function(si_no_pch target)
  set_target_properties(${target} PROPERTIES DISABLE_PRECOMPILE_HEADERS ON)
endfunction()
