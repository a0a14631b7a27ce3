// findFont: a path as is, or fontconfig's match for a name, with a warning
// when fontconfig fell back to another family.
#include <fontconfig/fontconfig.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <filesystem>
#include <string>
#include <system_error>

#include "owned_handle.h"
#include "swept/io/font.h"

namespace swept {

namespace {

/// A family name compared as fontconfig compares them: case and blanks aside.
std::string folded(std::string_view name) {
    std::string out;
    for (const char c : name)
        if (c != ' ') out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

bool isGenericFamily(std::string_view family) {
    static const std::array<const char*, 10> kGeneric = {"sans",    "sans-serif", "serif",     "monospace", "mono",
                                                         "cursive", "fantasy",    "system-ui", "emoji",     "math"};
    const std::string f = folded(family);
    return std::any_of(kGeneric.begin(), kGeneric.end(), [&](const char* g) { return f == g; });
}

/// Text meant as a path rather than a fontconfig name.
bool looksLikePath(std::string_view text) {
    if (text.find('/') != std::string_view::npos) return true;
    const std::string f = folded(text);
    for (const char* ext : {".ttf", ".otf", ".ttc", ".pfb", ".woff", ".woff2"}) {
        const std::string_view e(ext);
        if (f.size() > e.size() && f.compare(f.size() - e.size(), e.size(), e) == 0) return true;
    }
    return false;
}

}  // namespace

Expected<FontFile> findFont(std::string_view nameOrPath) {
    const std::string asked(nameOrPath);
    if (asked.empty()) return Error{"cannot find a font: no name or file given"};
    std::error_code ec;
    if (std::filesystem::is_regular_file(asked, ec)) return FontFile{asked, "", {}};
    if (looksLikePath(asked)) return Error{"cannot read font '" + asked + "': No such file or directory"};
    if (asked.find('\0') != std::string::npos) return Error{"cannot find a font: the name holds a NUL byte"};

    const OwnedHandle<FcConfig*, FcConfigDestroy> config(FcInitLoadConfigAndFonts());
    if (config.get() == nullptr)
        return Error{"cannot find font '" + asked + "': fontconfig could not load its configuration"};
    const OwnedHandle<FcPattern*, FcPatternDestroy> pattern(
        FcNameParse(reinterpret_cast<const FcChar8*>(asked.c_str())));
    if (pattern.get() == nullptr)
        return Error{"cannot find font '" + asked + "': fontconfig cannot parse it as a font name"};
    FcChar8* familyAsked = nullptr;
    const bool namesFamily = FcPatternGetString(pattern.get(), FC_FAMILY, 0, &familyAsked) == FcResultMatch;
    const std::string wanted = namesFamily ? reinterpret_cast<const char*>(familyAsked) : "";
    if (FcConfigSubstitute(config.get(), pattern.get(), FcMatchPattern) == FcFalse)
        return Error{"cannot find font '" + asked + "': fontconfig is out of memory"};
    FcDefaultSubstitute(pattern.get());
    FcResult result = FcResultNoMatch;
    const OwnedHandle<FcPattern*, FcPatternDestroy> match(FcFontMatch(config.get(), pattern.get(), &result));
    FcChar8* file = nullptr;
    if (match.get() == nullptr || FcPatternGetString(match.get(), FC_FILE, 0, &file) != FcResultMatch)
        return Error{"cannot find font '" + asked + "': fontconfig has no font that matches it"};

    FontFile found{reinterpret_cast<const char*>(file), "", {}};
    bool familyFound = wanted.empty() || isGenericFamily(wanted);
    FcChar8* family = nullptr;
    for (int k = 0; FcPatternGetString(match.get(), FC_FAMILY, k, &family) == FcResultMatch; ++k) {
        const std::string name = reinterpret_cast<const char*>(family);
        if (k == 0) found.family = name;
        if (folded(name) == folded(wanted)) familyFound = true;
    }
    if (!familyFound)
        found.warnings.push_back("no font of the family '" + wanted + "' is installed: fontconfig chose '" +
                                 found.family + "' (" + found.path + ") in its place");
    return found;
}

}  // namespace swept
