#include "io/dicom/vtkCardiacCTGenerator.h"

#include <vtkDICOMMetaData.h>
#include <vtkObjectFactory.h>

vtkStandardNewMacro(vtkCardiacCTGenerator);

vtkCardiacCTGenerator::~vtkCardiacCTGenerator() { SetFixedAttributes(nullptr); }

void vtkCardiacCTGenerator::PrintSelf(ostream& os, vtkIndent indent) {
  Superclass::PrintSelf(os, indent);
  os << indent
     << "FixedAttributes: " << (FixedAttributes ? FixedAttributes->GetNumberOfDataElements() : 0)
     << " elements\n";
}

void vtkCardiacCTGenerator::SetFixedAttributes(vtkDICOMMetaData* attributes) {
  if (attributes == FixedAttributes) return;
  if (FixedAttributes) FixedAttributes->UnRegister(this);
  FixedAttributes = attributes;
  if (FixedAttributes) FixedAttributes->Register(this);
  Modified();
}

bool vtkCardiacCTGenerator::GenerateInstance(vtkInformation* info) {
  if (!Superclass::GenerateInstance(info)) return false;
  if (FixedAttributes)
    for (auto it = FixedAttributes->Begin(); it != FixedAttributes->End(); ++it)
      MetaData->Set(it->GetTag(), it->GetValue());
  return true;
}
