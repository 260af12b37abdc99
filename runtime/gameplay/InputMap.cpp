#include "runtime/gameplay/InputMap.h"

#include "runtime/core/Text.h"
#include "runtime/gameplay/Keys.h"
#include "runtime/io/KageFile.h"
#include "runtime/io/Project.h"
#include "runtime/io/Xml.h"

#include <algorithm>
#include <set>

namespace kage::gameplay {

namespace {

std::vector<std::string> keyNameList() {
    std::vector<std::string> names;
    for (const KeyName& key : kKeyNames)
        names.emplace_back(key.name);
    return names;
}

std::vector<std::string> mouseButtonList() {
    return {std::begin(kMouseButtonNames), std::end(kMouseButtonNames)};
}

core::SourceLocation locateAttribute(const io::XmlDocument& document, const io::XmlElement& element,
                                     std::string_view name) {
    const io::XmlAttribute* attribute = element.attribute(name);
    return attribute ? document.locate(*attribute) : document.locate(element);
}

/** A <key> or <mouse> of an action; nullopt (reported) when its name is not a known one. */
std::optional<InputBinding> readBinding(const io::XmlDocument& document,
                                        const io::XmlElement& element,
                                        core::Diagnostics& diagnostics) {
    InputBinding binding;
    bool isKey = element.name == "key";
    const char* attribute = isKey ? "name" : "button";
    binding.device = isKey ? InputBinding::Device::Key : InputBinding::Device::MouseButton;
    binding.name = element.get(attribute, "");
    binding.where = locateAttribute(document, element, attribute);
    std::optional<int> code = isKey ? keyCode(binding.name) : mouseButtonCode(binding.name);
    if (!code) {
        diagnostics.error(
            binding.where,
            std::string(isKey ? "unknown key `" : "unknown mouse button `") + binding.name + "`" +
                core::didYouMean(binding.name, isKey ? keyNameList() : mouseButtonList()));
        return std::nullopt;
    }
    binding.code = *code;
    if (auto value = element.get("value"))
        binding.value = float(core::parseDouble(*value).value_or(1));
    return binding;
}

void readAction(const io::XmlDocument& document, const io::XmlElement& element, InputMap& map,
                core::Diagnostics& diagnostics) {
    InputAction action;
    action.name = element.get("name", "");
    action.doc = element.get("doc", "");
    action.command = std::string(core::trim(element.get("command", "")));
    action.where = document.locate(element);
    action.commandWhere = locateAttribute(document, element, "command");
    if (const InputAction* earlier = map.find(action.name)) {
        diagnostics.error(locateAttribute(document, element, "name"),
                          "action `" + action.name + "` is already defined at " +
                              earlier->where.toString());
        return;
    }
    for (const io::XmlElement& child : element.children) {
        if (child.name != "key" && child.name != "mouse") continue;
        auto binding = readBinding(document, child, diagnostics);
        if (!binding) continue;
        for (const InputBinding& other : action.bindings)
            if (other.device == binding->device && other.code == binding->code)
                diagnostics.error(binding->where, "`" + binding->name + "` is bound twice to `" +
                                                      action.name + "` (first at " +
                                                      other.where.toString() + ")");
        action.bindings.push_back(std::move(*binding));
    }
    map.actions.push_back(std::move(action));
}

void readLook(const io::XmlElement& element, InputMap& map) {
    map.look.enabled = element.get("mouse", "false") == "true" || element.get("mouse", "") == "1";
    if (auto value = element.get("sensitivity"))
        map.look.sensitivity = float(core::parseDouble(*value).value_or(0.15));
    map.look.invertY =
        element.get("invertY", "false") == "true" || element.get("invertY", "") == "1";
}

/** Where the project writes its `inputMap` setting (the project file itself if not found). */
core::SourceLocation settingLocation(const io::Project& project) {
    core::Diagnostics ignored;
    if (auto document = io::readXmlFile(project.file, ignored))
        for (const io::XmlElement* setting : document->root.childrenNamed("setting"))
            if (setting->get("name", "") == kInputMapSetting)
                return locateAttribute(*document, *setting, "value");
    return {project.file, 1, 1};
}

} // namespace

const InputAction* InputMap::find(std::string_view actionName) const {
    for (const InputAction& action : actions)
        if (action.name == actionName) return &action;
    return nullptr;
}

std::vector<std::string> InputMap::actionNames() const {
    std::vector<std::string> names;
    for (const InputAction& action : actions)
        names.push_back(action.name);
    return names;
}

float InputMap::value(const InputAction& action,
                      const std::function<bool(const InputBinding&)>& held) {
    float sum = 0.0f;
    for (const InputBinding& binding : action.bindings)
        if (held(binding)) sum += binding.value;
    return std::clamp(sum, -1.0f, 1.0f);
}

std::optional<InputMap> inputMapFromXml(const io::XmlDocument& document,
                                        core::Diagnostics& diagnostics) {
    int before = diagnostics.errorCount();
    InputMap map;
    map.name = document.root.get("name", "");
    map.file = document.path;
    const io::XmlElement* look = nullptr;
    for (const io::XmlElement& child : document.root.children) {
        if (child.name == "action") {
            readAction(document, child, map, diagnostics);
        } else if (child.name == "look") {
            if (look)
                diagnostics.error(document.locate(child), "<look> is given twice (first at line " +
                                                              std::to_string(look->line) + ")");
            look = &child;
            readLook(child, map);
        }
    }
    if (diagnostics.errorCount() > before) return std::nullopt;
    return map;
}

std::optional<InputMap> loadInputMapText(std::string_view text, const std::string& path,
                                         core::Diagnostics& diagnostics) {
    auto document = io::loadKageText(text, path, "inputmap", diagnostics);
    if (!document) return std::nullopt;
    return inputMapFromXml(*document, diagnostics);
}

std::optional<InputMap> loadInputMap(const std::string& path, core::Diagnostics& diagnostics) {
    auto document = io::loadKageFile(path, "inputmap", diagnostics);
    if (!document) return std::nullopt;
    return inputMapFromXml(*document, diagnostics);
}

std::optional<InputMap> loadProjectInputMap(const io::Project& project,
                                            const io::PackageFileSystem& files,
                                            core::Diagnostics& diagnostics) {
    std::optional<std::string> setting = project.setting(std::string(kInputMapSetting));
    if (!setting) {
        bool usesBase = std::find(project.packages.begin(), project.packages.end(), "Base") !=
                        project.packages.end();
        if (!usesBase) return InputMap{};
        setting = std::string(kDefaultInputMap);
    }
    std::string error;
    std::optional<std::string> file = files.tryResolve(*setting, &error);
    if (file && !files.exists(*setting)) error = "no such file";
    if (!file || !error.empty()) {
        diagnostics.error(settingLocation(project),
                          "input map `" + *setting + "`: " + (error.empty() ? "not found" : error));
        return std::nullopt;
    }
    auto map = loadInputMap(*file, diagnostics);
    if (map) map->packagePath = *setting;
    return map;
}

} // namespace kage::gameplay
