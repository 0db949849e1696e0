#include "io/pvd.hpp"

#include <vtkIndent.h>
#include <vtkNew.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLUtilities.h>

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "io/atomic_file.hpp"
#include "io/files.hpp"
#include "util/error.hpp"

namespace polydem {

namespace {

// 17 significant digits: the time read back by ParaView is the double that was written.
std::string exact_number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

}  // namespace

void PvdCollection::add(double time, const std::string& dataset_path) {
  namespace fs = std::filesystem;
  const fs::path folder = fs::path(path_).parent_path();
  const fs::path file = fs::path(dataset_path);
  // The snapshots sit next to the collection, so the relative name is the file name; a
  // dataset elsewhere keeps a path relative to the collection's folder.
  std::string relative = file.parent_path() == folder ? file.filename().string()
                                                      : file.lexically_relative(folder).string();
  if (relative.empty()) relative = file.string();
  entries_.push_back({time, relative});
  write();
}

// The collection through VTK's XML element classes (they escape file names containing '&',
// '<' or quotes):
//   <VTKFile type="Collection" version="0.1"><Collection>
//     <DataSet timestep="T" part="0" file="NAME_STEP.vtp"></DataSet> ...
void PvdCollection::write() const {
  vtkNew<vtkXMLDataElement> root;
  root->SetName("VTKFile");
  root->SetAttribute("type", "Collection");
  root->SetAttribute("version", "0.1");
  root->SetAttribute("byte_order", "LittleEndian");
  vtkNew<vtkXMLDataElement> collection;
  collection->SetName("Collection");
  for (const Entry& e : entries_) {
    vtkNew<vtkXMLDataElement> dataset;
    dataset->SetName("DataSet");
    dataset->SetAttribute("timestep", exact_number(e.time).c_str());
    dataset->SetAttribute("part", "0");
    dataset->SetAttribute("file", e.file.c_str());
    collection->AddNestedElement(dataset);
  }
  root->AddNestedElement(collection);

  std::ostringstream text;
  text << "<?xml version=\"1.0\"?>\n";
  vtkIndent indent;
  vtkXMLUtilities::FlattenElement(root, text, &indent, 0);
  text << '\n';
  ensure_parent_directory(path_);
  // Through a new temporary file and a rename: a failed write leaves the previous collection
  // intact (io/atomic_file.hpp).
  TemporaryFile file(path_, "ParaView collection");
  file.write(text.str());
  file.commit();
}

}  // namespace polydem
