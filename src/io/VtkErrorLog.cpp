#include "io/VtkErrorLog.h"

#include <vtkAlgorithm.h>
#include <vtkCommand.h>
#include <vtkExecutive.h>

#include <stdexcept>

#include "io/volume/HeaderText.h"

namespace cardio {

VtkErrorLog::VtkErrorLog() {
  callback_->SetCallback(&VtkErrorLog::record);
  callback_->SetClientData(this);
}

VtkErrorLog::~VtkErrorLog() {
  for (auto& [object, tag] : watched_) object->RemoveObserver(tag);
}

void VtkErrorLog::watch(vtkAlgorithm* algorithm) {
  watchObject(algorithm);
  watchObject(algorithm->GetExecutive());
}

void VtkErrorLog::watchObject(vtkObject* object) {
  watched_.emplace_back(object, object->AddObserver(vtkCommand::ErrorEvent, callback_));
}

void VtkErrorLog::throwIfAny(const std::string& path) const {
  if (!messages_.empty()) throw std::invalid_argument(path + ": " + messages_);
}

// "ERROR: In <source>, line <n>\n<class> (<address>): <message>" -> "<message>". The
// executive's "Algorithm ... returned failure" only repeats that a reader failed: dropped.
void VtkErrorLog::record(vtkObject*, unsigned long, void* self, void* text) {
  auto* log = static_cast<VtkErrorLog*>(self);
  std::string message = text ? static_cast<const char*>(text) : "VTK error";
  const auto newline = message.find('\n');
  const auto colon = message.find("): ", newline == std::string::npos ? 0 : newline);
  if (colon != std::string::npos) message = message.substr(colon + 3);
  message = HeaderText::trim(message.substr(0, message.find('\n')));
  if (message.rfind("Algorithm ", 0) == 0 && message.find("returned failure") != std::string::npos)
    message = log->messages_.empty() ? "VTK could not read the file" : "";
  if (!message.empty()) log->messages_ += (log->messages_.empty() ? "" : "; ") + message;
}

}  // namespace cardio
