#pragma once
// What a study's workspace belongs to (core/workspace/Workspace::study,
// WorkspaceFile::defaultPath): the phantom spec as given, else the input's absolute path, so `view`
// and `report` find the same workspace for one study.
#include <string>

namespace cardio {

std::string studyName(const std::string& input);

}  // namespace cardio
