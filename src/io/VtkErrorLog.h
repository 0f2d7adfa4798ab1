#pragma once
// VTK reports errors through vtkErrorMacro, which prints them and carries on; an ErrorEvent
// observer collects them instead, so that they become one exception naming the file.
#include <string>
#include <utility>
#include <vector>

#include <vtkCallbackCommand.h>
#include <vtkNew.h>

class vtkAlgorithm;
class vtkObject;

namespace cardio {

class VtkErrorLog {
 public:
  VtkErrorLog();
  ~VtkErrorLog();
  VtkErrorLog(const VtkErrorLog&) = delete;
  VtkErrorLog& operator=(const VtkErrorLog&) = delete;

  // Collects the errors of `algorithm` and of its executive, which reports failed requests.
  void watch(vtkAlgorithm* algorithm);
  // Throws std::invalid_argument "<path>: <messages>" when any error was collected.
  void throwIfAny(const std::string& path) const;

 private:
  static void record(vtkObject*, unsigned long, void* self, void* text);
  void watchObject(vtkObject* object);

  vtkNew<vtkCallbackCommand> callback_;
  std::vector<std::pair<vtkObject*, unsigned long>> watched_;
  std::string messages_;
};

}  // namespace cardio
