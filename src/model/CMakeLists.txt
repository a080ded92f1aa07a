# The model: plain definitions that the file formats, the renderer, the app and the
# command line all use (the painting's settings, Document, the limits), below io and
# render, so that the renderer needs no file format. Header-only.
add_library(waterpaint_model INTERFACE)
target_link_libraries(waterpaint_model INTERFACE waterpaint_sim)
