// Dump kind `contacts`: the force chains. One line cell per touching particle-particle contact,
// from the centroid of the particle with the smaller id to that of the other (the points are
// the particle centroids, in id order), with the contact force of the last force evaluation as
// cell data.
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include "io/dump_kind.hpp"
#include "io/vtk_polydata.hpp"
#include "sim/simulation.hpp"

namespace polydem {

namespace {

class ContactsDump : public DumpKind {
public:
  std::string name() const override { return "contacts"; }

  vtkSmartPointer<vtkPolyData> snapshot(const Simulation& sim) const override {
    const Particles& p = sim.particles();
    const ContactList& c = sim.contacts();
    auto data = vtkSmartPointer<vtkPolyData>::New();
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    // Point k is the centroid of particle k + 1 (id order, as the particles dump).
    points->SetNumberOfPoints(static_cast<vtkIdType>(p.size()));
    for (std::size_t i = 0; i < p.size(); ++i)
      points->SetPoint(static_cast<vtkIdType>(p.id[i] - 1), p.position[i].x, p.position[i].y, 0.0);

    vtkNew<vtkCellArray> lines;
    std::vector<int> pair_ids;
    std::vector<double> normal_force, tangential_force, overlap_area;
    std::vector<Vec2> force, normal;
    std::vector<int> sliding;
    for (std::size_t k = 0; k < c.size() && k < c.touching.size(); ++k) {
      if (!c.touching[k]) continue;
      // Written from the smaller id to the larger: the force on the first and the normal from
      // the first, negated when the storage order has the pair the other way round.
      const PairIndex pair = c.pairs[k];
      const bool flip = p.id[pair.i] > p.id[pair.j];
      const int a = flip ? p.id[pair.j] : p.id[pair.i];
      const int b = flip ? p.id[pair.i] : p.id[pair.j];
      const Vec2 f = flip ? -c.force[k] : c.force[k];
      const Vec2 nrm = flip ? -c.normal[k] : c.normal[k];
      const vtkIdType ends[2] = {a - 1, b - 1};
      lines->InsertNextCell(2, ends);
      pair_ids.push_back(a);
      pair_ids.push_back(b);
      normal_force.push_back(c.normal_force[k]);
      // The tangential part of the force vector of this evaluation (force = ft t - fn n with
      // t = perp(n)), so that it matches `force` also at run start, where the stored history
      // is not advanced.
      tangential_force.push_back(dot(f, perp(nrm)));
      force.push_back(f);
      normal.push_back(nrm);
      sliding.push_back(c.sliding[k]);
      overlap_area.push_back(c.overlap_area[k]);
    }
    data->SetPoints(points);
    data->SetLines(lines);
    vtkCellData* cells = data->GetCellData();
    add_integers(cells, "particles", pair_ids, 2);  // the two particle ids
    add_scalars(cells, "normal_force", normal_force);
    add_scalars(cells, "tangential_force", tangential_force);
    add_vectors(cells, "force", force);
    add_vectors(cells, "normal", normal);
    add_integers(cells, "sliding", sliding);
    add_scalars(cells, "overlap_area", overlap_area);
    return data;
  }
};

}  // namespace

std::unique_ptr<DumpKind> make_contacts_dump() { return std::make_unique<ContactsDump>(); }

}  // namespace polydem
