// Dump kind `particles`: every particle as its true polygon outline (world coordinates), one
// polygon cell per particle, with the particle's state as cell data. Cells are in id order
// (cell k is particle k + 1), whatever the storage order of the moment, so that snapshots
// compare row by row.
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <type_traits>

#include "analysis/particle_stress.hpp"
#include "io/dump_kind.hpp"
#include "io/vtk_polydata.hpp"
#include "sim/simulation.hpp"

namespace polydem {

namespace {

// Names of the shapes and materials as field data, so that the `shape` and `material` cell
// indices can be read as names.
template <class Named>
void add_names(vtkPolyData* data, const char* array_name, const std::vector<Named>& items) {
  vtkNew<vtkStringArray> names;
  names->SetName(array_name);
  for (const Named& item : items) names->InsertNextValue(item.name);
  data->GetFieldData()->AddArray(names);
}

class ParticlesDump : public DumpKind {
public:
  std::string name() const override { return "particles"; }

  vtkSmartPointer<vtkPolyData> snapshot(const Simulation& sim) const override {
    const Particles& p = sim.particles();
    auto data = vtkSmartPointer<vtkPolyData>::New();
    // Cells and their vertices in id order: cell k is particle k + 1 and its vertices follow
    // those of cell k - 1, whatever the storage order of the moment.
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(static_cast<vtkIdType>(p.world_vertices.size()));
    vtkNew<vtkCellArray> polygons;
    vtkIdType next = 0;
    for (const int i : p.index_of_id()) {
      polygons->InsertNextCell(p.vertex_count(i));
      for (int v = p.vertex_begin[i]; v < p.vertex_begin[i + 1]; ++v) {
        points->SetPoint(next, p.world_vertices[v].x, p.world_vertices[v].y, 0.0);
        polygons->InsertCellPoint(next++);
      }
    }
    data->SetPoints(points);
    data->SetPolys(polygons);
    add_cell_data(sim, data->GetCellData());
    add_names(data, "shape_names", sim.shapes());
    add_names(data, "material_names", sim.materials());
    return data;
  }

private:
  static void add_cell_data(const Simulation& sim, vtkCellData* cells) {
    const Particles& p = sim.particles();
    const std::size_t n = p.size();
    const std::vector<int> index = p.index_of_id();
    const auto by_id = [&index](const auto& values) {
      std::remove_cv_t<std::remove_reference_t<decltype(values)>> out(values.size());
      for (std::size_t k = 0; k < index.size(); ++k) out[k] = values[index[k]];
      return out;
    };
    add_integers(cells, "id", by_id(p.id));
    add_integers(cells, "shape", by_id(p.shape));
    add_integers(cells, "material", by_id(p.material));
    add_scalars(cells, "angle", by_id(p.angle));
    add_vectors(cells, "velocity", by_id(p.velocity));
    add_scalars(cells, "angular_velocity", by_id(p.omega));
    add_vectors(cells, "force", by_id(p.force));
    add_scalars(cells, "torque", by_id(p.torque));
    add_integers(cells, "coordination", by_id(particle_coordination(sim)));

    // Stress as a 3x3 tensor (row-major, z row and column zero: ParaView's tensor layout), with
    // its 2D invariants p and q for colouring.
    const std::vector<StressTensor> stress = by_id(particle_stresses(sim));
    std::vector<double> tensor;
    std::vector<double> mean, deviator;
    tensor.reserve(9 * n);
    for (const StressTensor& s : stress) {
      for (double component : {s.xx, s.xy, 0.0, s.xy, s.yy, 0.0, 0.0, 0.0, 0.0})
        tensor.push_back(component);
      mean.push_back(s.mean());
      deviator.push_back(s.deviator());
    }
    add_tuples(cells, "stress", tensor, 9);
    add_scalars(cells, "mean_stress", mean);
    add_scalars(cells, "deviatoric_stress", deviator);
  }
};

}  // namespace

std::unique_ptr<DumpKind> make_particles_dump() { return std::make_unique<ParticlesDump>(); }

}  // namespace polydem
