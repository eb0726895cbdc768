# The best escape the plant can fly from a ball: an Ipopt NLP on the plant's model (host only).
if(TARGET ocpgen_reference)
  ocpgen_find_fmt()
  add_library(sim_escape STATIC best_escape.cpp escape_nlp.cpp escape_report.cpp)
  target_include_directories(sim_escape PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(sim_escape PUBLIC sim_report ocpgen_reference PRIVATE fmt::fmt)
  ocpgen_warnings(sim_escape)
endif()
