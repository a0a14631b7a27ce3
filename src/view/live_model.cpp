#include "swept/view/live_model.h"

#include <utility>

#include "swept/io/read_file.h"
#include "swept/scene/swp_parse.h"

namespace swept {

std::optional<LiveModel> openLiveModel(const std::string& path, std::string& error, double debounceSeconds) {
    Expected<std::string, ReadError> read = readFile(path);
    if (!read) {
        error = (read.error().opened ? "cannot read '" : "cannot open '") + path + "'";
        return std::nullopt;
    }
    std::string text = std::move(*read);
    LiveModel live;
    live.watcher = FileWatcher(path, debounceSeconds);
    live.watcher.accept(text);
    live.session = EditSession(path, SwpModel{});
    (void)applyText(live, std::move(text));
    return live;
}

ReloadStatus applyText(LiveModel& live, std::string text) {
    OpenResult opened = openSession(live.session.path(), std::move(text));
    live.warnings = std::move(opened.warnings);
    if (!opened.session) {
        live.errors = std::move(opened.errors);
        return ReloadStatus::Failed;
    }
    live.session = std::move(*opened.session);
    live.errors.clear();
    live.deferredText.reset();
    return ReloadStatus::Reloaded;
}

ReloadStatus pollReload(LiveModel& live, double now) {
    std::optional<std::string> text = live.watcher.poll(now);
    if (!text) return ReloadStatus::None;
    if (live.session.dirty()) {
        // Keep the edits; errors of the new text still show.
        ParseResult parsed = parseSwp(*text, live.session.path());
        if (!parsed.model) {
            live.errors = std::move(parsed.errors);
            return ReloadStatus::Failed;
        }
        live.errors.clear();
        live.deferredText = std::move(*text);
        return ReloadStatus::Deferred;
    }
    return applyText(live, std::move(*text));
}

SaveResult saveLive(LiveModel& live) {
    const std::string text = live.session.text();
    SaveResult result = live.session.save();
    if (result.ok) {
        live.watcher.accept(text);
        live.errors.clear();
        live.deferredText.reset();
    }
    return result;
}

}  // namespace swept
