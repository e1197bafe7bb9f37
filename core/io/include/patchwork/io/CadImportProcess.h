#pragma once
// STEP and IGES read in a helper process (patchwork-import, installed beside patchwork-cli) with
// a memory and a time limit: Open CASCADE 7.6 crashes on some malformed files, and a file from a
// stranger must not take the editor's open document or the CLI down with it. A crash, a time-out
// or running out of memory is a BadInput error naming the file and what happened.
#include "patchwork/io/CadImport.h"

#include <atomic>
#include <functional>
#include <string>

namespace io {

struct CadIsolation {
    long memoryMegabytes = 0; // the helper's address-space limit; 0: none
    double timeoutSeconds = 0; // wall clock; 0: none
};

// Three quarters of physical memory and 10 minutes, or PATCHWORK_IMPORT_MEMORY_MB and
// PATCHWORK_IMPORT_TIMEOUT_S from the environment.
CadIsolation defaultIsolation();

// The helper: $PATCHWORK_IMPORT_HELPER, else beside this program, else the build tree's. Throws
// core::Error (Io) when there is none.
std::string importHelperPath();

// importCad's result, read by the helper. `progress` moves with the helper's; `cancel` stops it
// (killed at once; a core::Error of kind Cancelled).
CadImportResult importCadIsolated(const std::string& path,
                                  const std::function<void(double)>& progress = {},
                                  const std::atomic<bool>* cancel = nullptr,
                                  const CadIsolation& isolation = defaultIsolation());

namespace detail {
// The report as the helper hands it over: one "key value" line a field, one a message.
std::string reportText(const CadImportReport& report);
CadImportReport parseReport(const std::string& text);
} // namespace detail

} // namespace io
