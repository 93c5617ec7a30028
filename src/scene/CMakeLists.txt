# Scene description + FrameGeometry: pure data; knows nothing of motion, descriptors or sim.
# It names the image module's vocabularies (reconstruction filters, view transforms) in its
# render settings, hence the image dependency. materials/*.toml are compiled in
# (embedded_materials.cpp) so the default scene's materials are found from any directory.
file(GLOB _iat_material_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/materials/*.toml)
list(SORT _iat_material_files)
set(_iat_embedded_cpp ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_materials.cpp)
iat_embed_files(OUTPUT ${_iat_embedded_cpp} NAMESPACE iamatree::scene
  HEADER scene/embedded_materials.h FUNCTION embedded_materials TYPE EmbeddedMaterial
  TAG iat_toml NAME_WE DIR_FIELD ${PROJECT_SOURCE_DIR}/materials FILES ${_iat_material_files})

iat_add_module(scene
  SOURCES
    scene_file.cpp      # the one scene-file reader
    tree_spec.cpp       # [[tree]] tables
    performer_spec.cpp  # [[performer]] tables
    motion_options.cpp  # load/analysis options of those tables (motion_option_table.h)
    calibration_set.cpp # [[calibration_set]] tables
    performer_mesh.cpp  # stick-figure bones and joints as triangles (raster, export)
    material_library.cpp
    frame_range.cpp
    output_pattern.cpp
    tessellate.cpp      # meshes of FrameGeometry (export, tests)
    render_settings.cpp  # crop window pixels, the view transform of render.view
    camera_projection.cpp  # world -> camera -> NDC, shared by both renderers
    camera_keys.cpp     # [[camera.key]] interpolation
    camera_section.cpp  # [camera]: keys, framing, named shots
    part_materials.cpp  # built-in bark/leaf/ground fallback, shared by both renderers
    ${_iat_embedded_cpp}
  DEPS iamatree::image iamatree::color iamatree::core)
