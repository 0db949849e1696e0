// Dump kind `pores`: the pore network of the cylinder method (undrained cylinder). The points are
// the mesh vertices (particle centroids and wall points) followed by one centre per pore; the
// cells are first the pipes, as lines from one pore centre to the other, then the pores, as
// triangles, so that cell array values at ids 0 .. npipes-1 are pipes and the rest pores (the
// integer cell array `kind` says which: 0 pipe, 1 pore; ParaView's Threshold on it shows one
// family). An empty polydata while no pore network is running.
//
// Pores: pressure (absolute, Pa), excess_pressure (pressure - u0, Pa), void (V, m^3, the
// rate-form void the water fills, grain overlaps counted twice), storage (S = max(V, F), m^3),
// porosity (V / (triangle area * thickness)), area (triangle, m^2). Pipes: the mean pressure
// of their two pores, conductance (C = pi d^4 / (128 mu L), m^3/(Pa s)) and flow
// (C (u_a - u_b), m^3/s, positive from the pore of the smaller index to the other; the pipe's
// `pores` pair gives the two cell ids of its pores, counted among the pores from 0).
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <cmath>

#include "io/dump_kind.hpp"
#include "io/vtk_polydata.hpp"
#include "sim/pore_pressure.hpp"
#include "sim/simulation.hpp"

namespace polydem {

namespace {

class PoresDump : public DumpKind {
public:
  std::string name() const override { return "pores"; }

  vtkSmartPointer<vtkPolyData> snapshot(const Simulation& sim) const override {
    const PorePressure* water = sim.find_force<PorePressure>();
    if (!water) return empty_polydata();
    const PoreNetwork& net = water->network();
    const PoreMesh& mesh = net.mesh();
    const std::vector<Vec2> x = net.vertex_positions(sim.particles(), sim.walls());
    const std::size_t n_vertices = x.size();
    const std::size_t n_pores = mesh.pore_count();
    const FlowLinks& links = net.links();
    const std::size_t n_pipes = links.pipe_pores.size();
    const double u0 = net.settings().u0;
    const double t = net.settings().thickness;

    auto data = vtkSmartPointer<vtkPolyData>::New();
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(static_cast<vtkIdType>(n_vertices + n_pores));
    for (std::size_t v = 0; v < n_vertices; ++v)
      points->SetPoint(static_cast<vtkIdType>(v), x[v].x, x[v].y, 0.0);
    std::vector<double> area(n_pores);
    for (std::size_t i = 0; i < n_pores; ++i) {
      const auto& tri = mesh.triangles[i];
      const Vec2 c = (x[tri[0]] + x[tri[1]] + x[tri[2]]) / 3.0;
      points->SetPoint(static_cast<vtkIdType>(n_vertices + i), c.x, c.y, 0.0);
      area[i] = 0.5 * twice_signed_area(tri, x);
    }

    vtkNew<vtkCellArray> lines;
    vtkNew<vtkCellArray> polys;
    std::vector<int> kind, pair;
    std::vector<double> pressure, excess, volume, storage, porosity, cell_area, conductance, flow;
    const std::vector<double>& u = net.pressure();
    for (std::size_t k = 0; k < n_pipes; ++k) {
      const int a = links.pipe_pores[k][0], b = links.pipe_pores[k][1];
      const vtkIdType ends[2] = {static_cast<vtkIdType>(n_vertices + a),
                                 static_cast<vtkIdType>(n_vertices + b)};
      lines->InsertNextCell(2, ends);
      kind.push_back(0);
      pair.push_back(a);
      pair.push_back(b);
      const double mean = 0.5 * (u[a] + u[b]);
      pressure.push_back(mean);
      excess.push_back(mean - u0);
      volume.push_back(0.0);
      storage.push_back(0.0);
      porosity.push_back(0.0);
      cell_area.push_back(0.0);
      conductance.push_back(links.pipe_conductance[k]);
      flow.push_back(links.pipe_conductance[k] * (u[a] - u[b]));
    }
    for (std::size_t i = 0; i < n_pores; ++i) {
      const auto& tri = mesh.triangles[i];
      const vtkIdType corners[3] = {tri[0], tri[1], tri[2]};
      polys->InsertNextCell(3, corners);
      kind.push_back(1);
      pair.push_back(static_cast<int>(i));
      pair.push_back(static_cast<int>(i));
      pressure.push_back(u[i]);
      excess.push_back(u[i] - u0);
      volume.push_back(net.volume()[i]);
      storage.push_back(net.storage()[i]);
      const double solid = area[i] * t;
      porosity.push_back(solid > 0.0 ? net.volume()[i] / solid : 0.0);
      cell_area.push_back(area[i]);
      conductance.push_back(0.0);
      flow.push_back(0.0);
    }
    data->SetPoints(points);
    data->SetLines(lines);
    data->SetPolys(polys);
    vtkCellData* cells = data->GetCellData();
    add_integers(cells, "kind", kind);
    add_integers(cells, "pores", pair, 2);
    add_scalars(cells, "pressure", pressure);
    add_scalars(cells, "excess_pressure", excess);
    add_scalars(cells, "void", volume);
    add_scalars(cells, "storage", storage);
    add_scalars(cells, "porosity", porosity);
    add_scalars(cells, "area", cell_area);
    add_scalars(cells, "conductance", conductance);
    add_scalars(cells, "flow", flow);
    return data;
  }
};

}  // namespace

std::unique_ptr<DumpKind> make_pores_dump() { return std::make_unique<PoresDump>(); }

}  // namespace polydem
