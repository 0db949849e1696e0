#include "io/vtk_polydata.hpp"

#include <vtkCallbackCommand.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkDataSetAttributes.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkLongLongArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <cstring>

#include "io/atomic_file.hpp"
#include "util/error.hpp"

namespace polydem {

namespace {

// Collects the messages of VTK error and warning events. With an observer attached, VTK
// passes its messages to the observer instead of printing them. A VTK message is
// "ERROR: In FILE, line N\nCLASS (0x...): TEXT\n": only TEXT is kept.
void collect_message(vtkObject*, unsigned long, void* client_data, void* call_data) {
  auto* messages = static_cast<std::string*>(client_data);
  if (!call_data) return;
  std::string text = static_cast<const char*>(call_data);
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  const std::size_t line = text.rfind('\n');
  if (line != std::string::npos) text = text.substr(line + 1);
  const std::size_t origin = text.find("): ");
  if (origin != std::string::npos) text = text.substr(origin + 3);
  if (!messages->empty()) *messages += "; ";
  *messages += text;
}

// Why the writer failed, in words: its own messages, else its error code (below
// FirstVTKErrorCode the code is the system's errno, as vtkErrorCode::GetLastSystemError gives:
// a full disk is ENOSPC, a file over the size limit EFBIG).
std::string failure_reason(const std::string& messages, unsigned long code) {
  if (!messages.empty()) return messages;
  if (code > 0 && code < vtkErrorCode::FirstVTKErrorCode)
    return std::strerror(static_cast<int>(code));
  if (code == vtkErrorCode::OutOfDiskSpaceError) return "out of disk space";
  if (code != vtkErrorCode::NoError) return "VTK error code " + std::to_string(code);
  return "the VTK writer failed";
}

}  // namespace

void write_vtp(vtkPolyData* data, const std::string& path) {
  vtkNew<vtkXMLPolyDataWriter> writer;
  std::string messages;
  vtkNew<vtkCallbackCommand> observer;
  observer->SetCallback(collect_message);
  observer->SetClientData(&messages);
  // The writer reports a file it cannot open: that goes to the message. Its pipeline executive
  // then reports the failed request (a dump of the request): silenced, it says nothing more.
  vtkNew<vtkCallbackCommand> silence;
  writer->AddObserver(vtkCommand::ErrorEvent, observer);
  writer->AddObserver(vtkCommand::WarningEvent, observer);
  writer->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, silence);
  writer->GetExecutive()->AddObserver(vtkCommand::WarningEvent, silence);

  // Made in memory, then written through a temporary file and a rename (io/atomic_file.hpp): a
  // killed run or a full disk leaves no truncated snapshot under the final name, and the file
  // polydem writes is always the new one it created (VTK would open any name it is given,
  // following links). No fsync: one per snapshot is the cost it had before, and the snapshots
  // are files that a crash of the machine may lose as it may lose the run itself.
  writer->WriteToOutputStringOn();
  writer->SetInputData(data);
  // Binary appended, zlib-compressed, 64-bit headers: compact files of any size, read by
  // every ParaView since 5.0.
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  writer->SetCompressorTypeToZLib();
  writer->SetHeaderTypeToUInt64();
  if (writer->Write() != 1 || writer->GetErrorCode() != 0)
    throw Error("cannot write VTK file '" + path +
                "': " + failure_reason(messages, writer->GetErrorCode()));
  TemporaryFile file(path, "VTK file");
  file.write(writer->GetOutputString());
  file.commit(/*sync=*/false);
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
