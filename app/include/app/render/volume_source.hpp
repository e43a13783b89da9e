#pragma once
// Pre-operative volumes for the overlay: a scans::SeriesVolume becomes the
// engine's 16-bit VolumeData, placed in the cube's box; a transfer-function
// preset (scans/transfer_presets.hpp) becomes the engine's table and window.
#include <glm/glm.hpp>
#include <string>

#include "core/result.hpp"
#include "engine/volume.hpp"
#include "scans/series_volume.hpp"
#include "scans/transfer_presets.hpp"

namespace ts::render {

gfx::VolumeData toVolumeData(const scans::SeriesVolume& volume);

// The preset's table for gfx::Renderer::addTransferFunction.
gfx::TransferFunction toTransferFunction(const scans::TransferTable& table);
gfx::ValueWindow toValueWindow(const scans::ValueRange& range);

// Physical extent (mm) of the volume: columns·Δx, rows·Δy, slices·Δz.
glm::dvec3 physicalExtent(const scans::SeriesVolume& volume);

// "phantom:ct", "phantom:mr" (the embedded demo patient) or a folder holding one series.
Result<scans::SeriesVolume> loadVolumeSource(const std::string& source);

}  // namespace ts::render
