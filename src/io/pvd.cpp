#include "io/pvd.hpp"

#include <unistd.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLUtilities.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "io/atomic_file.hpp"
#include "io/files.hpp"
#include "util/error.hpp"

namespace polydem {

namespace {

const char* const kHead =
    "<?xml version=\"1.0\"?>\n"
    "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
    "  <Collection>\n";
// With the blank line the collection always had.
const char* const kTail = "  </Collection>\n</VTKFile>\n\n";

// 17 significant digits: the time read back by ParaView is the double that was written.
std::string exact_number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

// XML's five escapes, for an attribute value in double quotes.
std::string escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// The element of one snapshot, empty-element form: its only '<' is its first (add() relies on
// it).
std::string entry_text(const PvdCollection::Entry& e) {
  return "    <DataSet timestep=\"" + exact_number(e.time) + "\" part=\"0\" file=\"" +
         escaped(e.file) + "\"/>\n";
}

// Writes all of `text` at `offset`; false with errno set when a write fails.
bool write_at(int fd, const std::string& text, long offset) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t written = ::pwrite(fd, text.data() + done, text.size() - done,
                                     static_cast<off_t>(offset + static_cast<long>(done)));
    if (written < 0 && errno == EINTR) continue;
    if (written <= 0) {
      if (written == 0) errno = ENOSPC;
      return false;
    }
    done += static_cast<std::size_t>(written);
  }
  return true;
}

// write_at in pieces that each lie within one page of the file, written where they go in an
// order that leaves well-formed character data after any of them (the region holds spaces
// before): page by page, except that an entity ('&...;') cut by a page's end has its part in the
// next page written first (plain text there) and completed by its '&' part after. A process
// killed between two pieces leaves no broken character.
bool write_in_pages(int fd, const std::string& text, long offset) {
  constexpr long kPage = 4096;
  std::size_t done = 0;
  while (done < text.size()) {
    const long at = offset + static_cast<long>(done);
    const std::size_t end =
        std::min(text.size(), done + static_cast<std::size_t>(kPage - at % kPage));
    std::size_t next = end;
    if (end < text.size()) {
      const std::size_t amp = text.rfind('&', end - 1);
      const std::size_t semi = amp == std::string::npos ? amp : text.find(';', amp);
      if (amp != std::string::npos && amp >= done && semi != std::string::npos && semi >= end) {
        next = semi + 1;
        if (!write_at(fd, text.substr(end, next - end), offset + static_cast<long>(end)))
          return false;
      }
    }
    if (!write_at(fd, text.substr(done, end - done), at)) return false;
    done = next;
  }
  return true;
}

}  // namespace

PvdCollection::~PvdCollection() {
  if (fd_ >= 0) {
    ::fsync(fd_);  // never throws: a failure of the last sync was reported by end of run
    ::close(fd_);
  }
}

void PvdCollection::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

void PvdCollection::continue_file(double time) {
  std::error_code ec;
  if (!std::filesystem::exists(path_, ec)) return;
  vtkXMLDataElement* root = vtkXMLUtilities::ReadElementFromFile(path_.c_str());
  const auto not_a_collection = [&](const std::string& why) {
    if (root) root->Delete();
    return Error("cannot continue the ParaView collection '" + path_ + "': " + why +
                 " (give `append no` to start a new one)");
  };
  if (!root) throw not_a_collection("it is not an XML file");
  vtkXMLDataElement* collection = root->FindNestedElementWithName("Collection");
  const char* type = root->GetAttribute("type");
  if (std::string(root->GetName()) != "VTKFile" || !type || std::string(type) != "Collection" ||
      !collection)
    throw not_a_collection("it is not a VTK collection");
  std::vector<Entry> kept;
  for (int k = 0; k < collection->GetNumberOfNestedElements(); ++k) {
    vtkXMLDataElement* dataset = collection->GetNestedElement(k);
    const char* step_time = dataset->GetAttribute("timestep");
    const char* file = dataset->GetAttribute("file");
    if (std::string(dataset->GetName()) != "DataSet" || !step_time || !file)
      throw not_a_collection("element " + std::to_string(k + 1) + " is not a DataSet");
    char* end = nullptr;
    const double t = std::strtod(step_time, &end);
    if (end == step_time || *end != '\0')
      throw not_a_collection("element " + std::to_string(k + 1) + " has no number as timestep");
    if (t <= time) kept.push_back({t, file});
  }
  root->Delete();
  entries_ = std::move(kept);
  rewrite();
}

void PvdCollection::drop_after(double time) {
  std::size_t keep = entries_.size();
  while (keep > 0 && entries_[keep - 1].time > time) --keep;
  if (keep == entries_.size()) return;
  entries_.resize(keep);
  rewrite();
}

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
  const std::string element = entry_text(entries_.back());
  if (fd_ < 0 || static_cast<long>(element.size()) > reserve_end_ - cursor_) {
    rewrite();
    return;
  }
  // Into the reserve: the element with a space for its '<' (character data), then the '<'.
  std::string hidden = element;
  const std::size_t opening = element.find('<');
  hidden[opening] = ' ';
  if (!write_in_pages(fd_, hidden, cursor_) ||
      !write_at(fd_, "<", cursor_ + static_cast<long>(opening))) {
    const std::string reason = std::strerror(errno);
    entries_.pop_back();
    const bool restored = write_at(fd_, std::string(element.size(), ' '), cursor_);
    throw Error("cannot write ParaView collection '" + path_ + "': " + reason +
                (restored ? " (the collection is kept as it was)" : ""));
  }
  cursor_ += static_cast<long>(element.size());
  bytes_written_ += static_cast<long>(element.size()) + 1;
}

void PvdCollection::rewrite() {
  close();
  std::string text = kHead;
  for (const Entry& e : entries_) text += entry_text(e);
  const long cursor = static_cast<long>(text.size());
  const long reserve = std::max(kPvdMinReserve, cursor);
  text.append(static_cast<std::size_t>(reserve), ' ');
  text += kTail;
  ensure_parent_directory(path_);
  // Through a new temporary file and a rename: a failed write leaves the previous collection
  // intact (io/atomic_file.hpp); the renamed file stays open for the snapshots to come.
  TemporaryFile file(path_, "ParaView collection");
  file.write(text);
  bytes_written_ += static_cast<long>(text.size());
  fd_ = file.commit_keeping_open();
  cursor_ = cursor;
  reserve_end_ = cursor + reserve;
}

void PvdCollection::sync() {
  if (fd_ >= 0 && ::fsync(fd_) != 0)
    throw Error("cannot write ParaView collection '" + path_ + "': " + std::strerror(errno));
}

}  // namespace polydem
