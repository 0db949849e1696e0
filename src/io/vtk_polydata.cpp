#include "io/vtk_polydata.hpp"

#include <vtkCallbackCommand.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkDataSetAttributes.h>
#include <vtkDoubleArray.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkLongLongArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include "util/error.hpp"

namespace polydem {

namespace {

// Collects the messages of VTK error and warning events. With an observer attached, VTK
// passes its messages to the observer instead of printing them.
void collect_message(vtkObject*, unsigned long, void* client_data, void* call_data) {
  auto* messages = static_cast<std::string*>(client_data);
  if (call_data) {
    if (!messages->empty()) *messages += "; ";
    *messages += static_cast<const char*>(call_data);
  }
}

std::string trim(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  return text;
}

}  // namespace

void write_vtp(vtkPolyData* data, const std::string& path) {
  vtkNew<vtkXMLPolyDataWriter> writer;
  std::string messages;
  vtkNew<vtkCallbackCommand> observer;
  observer->SetCallback(collect_message);
  observer->SetClientData(&messages);
  // The writer reports a file it cannot open; its pipeline executive then reports the failed
  // request: both go to the message, neither to the screen.
  for (vtkObject* source :
       {static_cast<vtkObject*>(writer), static_cast<vtkObject*>(writer->GetExecutive())}) {
    source->AddObserver(vtkCommand::ErrorEvent, observer);
    source->AddObserver(vtkCommand::WarningEvent, observer);
  }

  writer->SetFileName(path.c_str());
  writer->SetInputData(data);
  // Binary appended, zlib-compressed, 64-bit headers: compact files of any size, read by
  // every ParaView since 5.0.
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  writer->SetCompressorTypeToZLib();
  writer->SetHeaderTypeToUInt64();
  if (writer->Write() != 1 || writer->GetErrorCode() != 0) {
    throw Error("cannot write VTK file '" + path + "'" +
                (messages.empty() ? std::string() : ": " + trim(messages)));
  }
}

namespace {
// A named VTK array of `components` per tuple, filled from a flat list of values.
template <class VtkArray, class Value>
void add_array(vtkDataSetAttributes* attributes, const char* name, const std::vector<Value>& values,
               int components) {
  vtkNew<VtkArray> array;
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(static_cast<vtkIdType>(values.size() / components));
  for (std::size_t k = 0; k < values.size(); ++k)
    array->SetValue(static_cast<vtkIdType>(k), values[k]);
  attributes->AddArray(array);
}
}  // namespace

void add_scalars(vtkDataSetAttributes* attributes, const char* name,
                 const std::vector<double>& values) {
  add_tuples(attributes, name, values, 1);
}

void add_integers(vtkDataSetAttributes* attributes, const char* name,
                  const std::vector<int>& values, int components) {
  add_array<vtkIntArray>(attributes, name, values, components);
}

void add_vectors(vtkDataSetAttributes* attributes, const char* name,
                 const std::vector<Vec2>& values) {
  std::vector<double> tuples;
  tuples.reserve(3 * values.size());
  for (const Vec2& v : values) {
    tuples.push_back(v.x);
    tuples.push_back(v.y);
    tuples.push_back(0.0);
  }
  add_tuples(attributes, name, tuples, 3);
}

void add_tuples(vtkDataSetAttributes* attributes, const char* name,
                const std::vector<double>& values, int components) {
  add_array<vtkDoubleArray>(attributes, name, values, components);
}

void add_time(vtkPolyData* data, double time, long step) {
  vtkNew<vtkDoubleArray> time_value;
  time_value->SetName("TimeValue");
  time_value->InsertNextValue(time);
  data->GetFieldData()->AddArray(time_value);
  vtkNew<vtkLongLongArray> step_value;
  step_value->SetName("step");
  step_value->InsertNextValue(step);
  data->GetFieldData()->AddArray(step_value);
}

vtkSmartPointer<vtkPolyData> empty_polydata() {
  // With an (empty) point array, so that the file has the Points element readers expect.
  auto data = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  data->SetPoints(points);
  return data;
}

}  // namespace polydem
