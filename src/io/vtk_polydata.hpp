#pragma once
// Small helpers around VTK's own polydata classes and XML writer, shared by the dump kinds.
// Output is VTK XML PolyData (.vtp), binary appended data compressed with zlib.
#include <vtkSmartPointer.h>

#include <string>
#include <vector>

#include "core/vec2.hpp"

class vtkDataSetAttributes;
class vtkPolyData;

namespace polydem {

// Writes `data` to `path` with vtkXMLPolyDataWriter, through PATH.tmp and a rename, so that
// `path` is either complete or absent. A VTK error (cannot open the file, disk full) becomes a
// polydem::Error naming the file, instead of a message on the screen; no PATH.tmp is left.
void write_vtp(vtkPolyData* data, const std::string& path);

// Cell or point data arrays (attach to data->GetCellData() or GetPointData()).
// Vectors are written with three components (z = 0) so that ParaView glyphs and the
// calculator treat them as vectors.
void add_scalars(vtkDataSetAttributes* attributes, const char* name,
                 const std::vector<double>& values);
void add_integers(vtkDataSetAttributes* attributes, const char* name,
                  const std::vector<int>& values, int components = 1);
void add_vectors(vtkDataSetAttributes* attributes, const char* name,
                 const std::vector<Vec2>& values);
// Rows of `components` doubles each (for example 9 for a 3x3 tensor).
void add_tuples(vtkDataSetAttributes* attributes, const char* name,
                const std::vector<double>& values, int components);

// Field data of a snapshot: TimeValue (ParaView's name for the time of a dataset) and step.
void add_time(vtkPolyData* data, double time, long step);

// An empty polydata (no points, no cells): a valid file for steps where a kind has nothing.
vtkSmartPointer<vtkPolyData> empty_polydata();

}  // namespace polydem
