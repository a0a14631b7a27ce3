// A model file kept open: edited in a session, reloaded when it changes on
// disk, with the last good model kept while the file does not parse.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "swept/scene/swp_model.h"
#include "swept/view/edit_session.h"
#include "swept/view/file_watch.h"

namespace swept {

struct LiveModel {
    EditSession session;  ///< over the last text that parsed
    FileWatcher watcher;
    /// Errors (file:line:column) of the newest text read, when it did not
    /// parse; empty when the session shows the file as it is.
    std::vector<Diagnostic> errors;
    std::vector<Diagnostic> warnings;
    /// Text that changed on disk while the session had unsaved edits; it
    /// waits for applyText (the edits would be lost) or a save (which
    /// overwrites it).
    std::optional<std::string> deferredText;
};

/// Opens `path`. A file that does not parse still opens, with an empty
/// model and its errors, so that fixing it in an editor shows it. nullopt
/// (and `error`) only when the file cannot be read.
[[nodiscard]] std::optional<LiveModel> openLiveModel(const std::string& path, std::string& error,
                                                     double debounceSeconds = 0.25);

/// What pollReload did.
enum class ReloadStatus {
    None,      ///< no settled change
    Reloaded,  ///< the new text parsed and replaced the model (undo history restarts)
    Failed,    ///< the new text has errors: the last good model stays, errors are set
    Deferred,  ///< the new text parsed, but unsaved edits are kept: see deferredText
};

/// Polls the watcher at time `now` and applies a settled change.
ReloadStatus pollReload(LiveModel& live, double now);

/// Parses `text` as the file's content; on success replaces the session
/// (Reloaded), otherwise keeps it and records the errors (Failed).
ReloadStatus applyText(LiveModel& live, std::string text);

/// Saves the session and tells the watcher, so that the save is not
/// reloaded as a change; clears errors and deferred text on success.
SaveResult saveLive(LiveModel& live);

}  // namespace swept
