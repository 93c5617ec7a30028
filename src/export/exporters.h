#pragma once
// One frame's geometry, camera and lights for other renderers (docs/CLI.md "export"):
//  - OBJ (+ .mtl): trunks and branches as watertight tube meshes, leaves as camera-facing quads
//    with uvs and the alpha mask as map_d (Blender's OBJ importer reads it); camera and lights in
//    a JSON sidecar (OBJ has neither).
//  - Embree XML (+ .ecs): the format Embree's tutorials read (`pathtracer -c frame.ecs`):
//    trunks and branches as TriangleMesh, leaves as one opaque QuadMesh per colour, ground quad;
//    camera and sun/sky as command-line options in the .ecs file.
#include <span>
#include <string>

#include "core/enum_names.h"
#include "scene/frame_geometry.h"
#include "scene/scene.h"
#include "scene/tessellate.h"

namespace iamatree::exporter {

enum class ExportFormat { Obj, EmbreeXml };
inline constexpr EnumName<ExportFormat> kExportFormatNames[] = {
    {ExportFormat::Obj, "obj"}, {ExportFormat::EmbreeXml, "embree-xml"}};
constexpr std::span<const EnumName<ExportFormat>> enum_names(ExportFormat) {
    return kExportFormatNames;
}

struct ExportResult {
    std::string main_file;  // the .obj or .xml
    std::size_t triangles = 0, leaves = 0;
};

ExportResult export_obj(const scene::Scene& scene, const scene::FrameGeometry& geometry,
                        const scene::TessellationOptions& options, const std::string& dir,
                        const std::string& stem);
ExportResult export_embree_xml(const scene::Scene& scene, const scene::FrameGeometry& geometry,
                               const scene::TessellationOptions& options, const std::string& dir,
                               const std::string& stem);

}  // namespace iamatree::exporter
