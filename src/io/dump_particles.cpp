// Dump kind `particles`: every particle as its true polygon outline (world coordinates), one
// polygon cell per particle, with the particle's state as cell data.
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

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
    const Particles& p = sim.particles;
    const std::size_t n = p.size();
    auto data = vtkSmartPointer<vtkPolyData>::New();
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(static_cast<vtkIdType>(p.world_vertices.size()));
    for (std::size_t v = 0; v < p.world_vertices.size(); ++v)
      points->SetPoint(static_cast<vtkIdType>(v), p.world_vertices[v].x, p.world_vertices[v].y,
                       0.0);
    vtkNew<vtkCellArray> polygons;
    for (std::size_t i = 0; i < n; ++i) {
      polygons->InsertNextCell(p.vertex_count(i));
      for (int v = p.vertex_begin[i]; v < p.vertex_begin[i + 1]; ++v) polygons->InsertCellPoint(v);
    }
    data->SetPoints(points);
    data->SetPolys(polygons);
    add_cell_data(sim, data->GetCellData());
    add_names(data, "shape_names", sim.shapes);
    add_names(data, "material_names", sim.materials);
    return data;
  }

private:
  static void add_cell_data(const Simulation& sim, vtkCellData* cells) {
    const Particles& p = sim.particles;
    const std::size_t n = p.size();
    std::vector<int> id(n);
    for (std::size_t i = 0; i < n; ++i) id[i] = static_cast<int>(i + 1);
    add_integers(cells, "id", id);
    add_integers(cells, "shape", p.shape);
    add_integers(cells, "material", p.material);
    add_scalars(cells, "angle", p.angle);
    add_vectors(cells, "velocity", p.velocity);
    add_scalars(cells, "angular_velocity", p.omega);
    add_vectors(cells, "force", p.force);
    add_scalars(cells, "torque", p.torque);
    add_integers(cells, "coordination", particle_coordination(sim));

    // Stress as a 3x3 tensor (row-major, z row and column zero: ParaView's tensor layout), with
    // its 2D invariants p and q for colouring.
    const std::vector<StressTensor> stress = particle_stresses(sim);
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
