#pragma once
// A CT image generator whose output carries attributes the caller fixes per file: the series
// and instance identifiers of a multi-phase export, and the cardiac tags (0020,9241 and the
// trigger times) that vtkDICOMCTGenerator drops because the classic CT IOD does not list them.
#include <vtkDICOMCTGenerator.h>

class vtkDICOMMetaData;

class vtkCardiacCTGenerator : public vtkDICOMCTGenerator {
 public:
  static vtkCardiacCTGenerator* New();
  vtkTypeMacro(vtkCardiacCTGenerator, vtkDICOMCTGenerator);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  // Attributes copied over the generated ones, unchanged (not owned beyond the next write).
  void SetFixedAttributes(vtkDICOMMetaData* attributes);

  bool GenerateInstance(vtkInformation* info) override;

 protected:
  vtkCardiacCTGenerator() = default;
  ~vtkCardiacCTGenerator() override;

 private:
  vtkDICOMMetaData* FixedAttributes = nullptr;

  vtkCardiacCTGenerator(const vtkCardiacCTGenerator&) = delete;
  void operator=(const vtkCardiacCTGenerator&) = delete;
};
