// Dump kind `walls`: the four walls of the box as line segments, each spanning between its two
// neighbouring walls, with the force of the particles on the wall and its normal stress. An
// empty polydata when the walls are not active.
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include "io/dump_kind.hpp"
#include "io/vtk_polydata.hpp"
#include "sim/simulation.hpp"

namespace polydem {

namespace {

class WallsDump : public DumpKind {
public:
  std::string name() const override { return "walls"; }

  vtkSmartPointer<vtkPolyData> snapshot(const Simulation& sim) const override {
    const Walls& w = sim.walls();
    if (!w.active) return empty_polydata();
    auto data = vtkSmartPointer<vtkPolyData>::New();
    // Corners: 0 bottom-left, 1 bottom-right, 2 top-right, 3 top-left.
    const double left = w.position[kLeft], right = w.position[kRight];
    const double bottom = w.position[kBottom], top = w.position[kTop];
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->InsertNextPoint(left, bottom, 0.0);
    points->InsertNextPoint(right, bottom, 0.0);
    points->InsertNextPoint(right, top, 0.0);
    points->InsertNextPoint(left, top, 0.0);
    // One segment per wall, in side order (left, right, bottom, top), so cell k is side k.
    const vtkIdType ends[kWallCount][2] = {{0, 3}, {1, 2}, {0, 1}, {3, 2}};
    vtkNew<vtkCellArray> lines;
    for (const auto& segment : ends) lines->InsertNextCell(2, segment);
    data->SetPoints(points);
    data->SetLines(lines);

    std::vector<int> side, contacts;
    std::vector<double> position, stress;
    std::vector<Vec2> force, velocity;
    vtkNew<vtkStringArray> names;
    names->SetName("name");
    for (int s = 0; s < kWallCount; ++s) {
      side.push_back(s);
      names->InsertNextValue(wall_name(s));
      position.push_back(w.position[s]);
      velocity.push_back(s <= kRight ? Vec2{w.velocity[s], 0.0} : Vec2{0.0, w.velocity[s]});
      force.push_back(w.force[s]);
      stress.push_back(w.stress(s, sim.thickness()));
      contacts.push_back(w.contacts[s]);
    }
    vtkCellData* cells = data->GetCellData();
    add_integers(cells, "side", side);
    cells->AddArray(names);
    add_scalars(cells, "position", position);
    add_vectors(cells, "velocity", velocity);
    add_vectors(cells, "force", force);
    add_scalars(cells, "stress", stress);
    add_integers(cells, "contacts", contacts);
    return data;
  }
};

}  // namespace

std::unique_ptr<DumpKind> make_walls_dump() { return std::make_unique<WallsDump>(); }

}  // namespace polydem
