#pragma once
// Where a study's workspace is kept (WorkspaceFile::defaultPath) and what it was opened from
// (Workspace::study): the phantom spec as given, else the input's absolute path, so `view` and
// `report` find the same workspace file for one input. Whether that file is this study's is
// decided by its identity (core/workspace/StudyIdentity), never by this name: another patient
// imported into the same folder has the same name.
#include <string>

namespace cardio {

std::string studyName(const std::string& input);

}  // namespace cardio
