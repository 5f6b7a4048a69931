// VTK XML files (binary, zlib-compressed) encoded in memory and written by our checked write: VTK
// 9.1's writers free their position arrays twice when the disk fills under them (SIGSEGV in
// vtkXMLUnstructuredDataWriter::DeletePositionArrays), and ours name the file on any refusal.
#pragma once

#include <vtkDataObject.h>
#include <vtkNew.h>

#include <filesystem>
#include <string>

#include "bfsph/atomic_file.hpp"
#include "bfsph/error.hpp"

namespace bfsph {

namespace detail {

// The writer's encoded file by reference: GetOutputString() returns a copy, which at 10^6
// particles would hold the file twice.
template <class Writer>
class InMemoryXmlWriter : public Writer {
 public:
  static InMemoryXmlWriter* New() {
    auto* writer = new InMemoryXmlWriter;
    writer->InitializeObjectBase();
    return writer;
  }
  const std::string& encoded() const { return this->OutputString; }
};

}  // namespace detail

// Writes `data` to `path` directly with a Writer (vtkXMLUnstructuredGridWriter,
// vtkXMLPolyDataWriter, ...); callers stage it (write_atomically). `what` names the data in the
// error when VTK cannot encode it.
template <class Writer>
void write_vtk_xml(const std::filesystem::path& path, vtkDataObject* data, const char* what) {
  vtkNew<detail::InMemoryXmlWriter<Writer>> writer;
  writer->SetInputData(data);
  writer->SetDataModeToBinary();
  writer->SetCompressorTypeToZLib();
  writer->WriteToOutputStringOn();
  if (writer->Write() != 1)
    throw RunError(path.string() + ": VTK could not encode " + std::string(what));
  write_file(path, writer->encoded());
}

}  // namespace bfsph
