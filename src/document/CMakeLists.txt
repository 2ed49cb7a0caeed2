# document: what an editor needs around a table file: its exact bytes, undo history, atomic
# save, crash recovery, watching the file. POSIX file handling; no SDL, no ImGui.
file(GLOB document_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(gyropanel_document STATIC ${document_sources})
target_link_libraries(gyropanel_document PUBLIC gyropanel_model)
