#pragma once

#include "runtime/core/Error.h"

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace kage::io {
class PackageFileSystem;
struct Project;
struct XmlDocument;
} // namespace kage::io

namespace kage::gameplay {

/** One key or mouse button bound to an action, and the value it gives the action while held. */
struct InputBinding {
    enum class Device { Key, MouseButton };
    Device device = Device::Key;
    int code = 0;       // a GLFW key code (Keys.h) or a GLFW mouse button number (0 = left)
    std::string name;   // as the map writes it: "LeftShift", "left"
    float value = 1.0f; // −1..1: 1 for a button, ±1 for the two sides of an axis
    core::SourceLocation where;
};

/** A named action ("MoveForward", "Use"): what it is for, what drives it, what it runs. */
struct InputAction {
    std::string name;
    std::string doc;
    std::string command; // a console command line run on the press edge, "" for none
    std::vector<InputBinding> bindings;
    core::SourceLocation where;        // the <action>
    core::SourceLocation commandWhere; // its `command` attribute
};

/** How mouse motion turns the view: degrees per pixel, and whether up looks down. */
struct MouseLook {
    bool enabled = false;
    float sensitivity = 0.15f; // degrees per pixel
    bool invertY = false;
};

/**
 * A project's input map (`.kinputmap`, schemas/inputmap.xsd): keys and mouse buttons → actions →
 * command lines, the mapper of thesis 1.3.4 and 6.1. The input system (InputSystem.h) evaluates
 * it every step; the player controller reads the actions' values from Session::actions, and the
 * action names are also the vocabulary of scripted input (InputScript.h).
 * \code
 * <inputmap name="Default">
 *     <action name="MoveForward" doc="Walk forward."><key name="W"/><key name="Up"/></action>
 *     <action name="Strafe" doc="Step sideways."><key name="D"/><key name="A" value="-1"/></action>
 *     <action name="Attack"><mouse button="left"/></action>
 *     <action name="Use" command="Player.Inventory.Use"/>
 *     <look mouse="true" sensitivity="0.15"/>
 * </inputmap>
 * \endcode
 * An action's value is the sum of the values of its held bindings, clamped to −1..1 (W and Up
 * together still give 1; A and D of one axis cancel). An action is *down* while the magnitude
 * of its value is at least 0.5; its command runs on the tick it goes from up to down.
 */
struct InputMap {
    std::string name;
    std::string file;                 // where it was read from ("" for the empty map)
    std::string packagePath;          // the package path a project named it by, else ""
    std::vector<InputAction> actions; // in file order
    MouseLook look;

    const InputAction* find(std::string_view actionName) const;
    std::vector<std::string> actionNames() const;
    /** The value of `action` when `held` says which of its bindings are held. */
    static float value(const InputAction& action,
                       const std::function<bool(const InputBinding&)>& held);
};

/** The project setting that names the input map, and the map used when it is absent. */
inline constexpr std::string_view kInputMapSetting = "inputMap";
inline constexpr std::string_view kDefaultInputMap = "Base/input/default.kinputmap";

/**
 * Reads an input map: XML, schema, then what a schema cannot say, each error located —
 * unknown key or mouse button names (with the closest name), an action defined twice, a binding
 * listed twice in one action, more than one <look>. nullopt when anything is wrong.
 */
std::optional<InputMap> loadInputMap(const std::string& path, core::Diagnostics& diagnostics);
std::optional<InputMap> loadInputMapText(std::string_view text, const std::string& path,
                                         core::Diagnostics& diagnostics);
std::optional<InputMap> inputMapFromXml(const io::XmlDocument& document,
                                        core::Diagnostics& diagnostics);

/**
 * The map a project plays with: its `inputMap` setting (a package path), else
 * kDefaultInputMap when the project uses package Base, else the empty map (no actions). A
 * setting that does not resolve to a file is an error at the <setting>; a broken map gives its
 * own located errors. nullopt on any error.
 */
std::optional<InputMap> loadProjectInputMap(const io::Project& project,
                                            const io::PackageFileSystem& files,
                                            core::Diagnostics& diagnostics);

} // namespace kage::gameplay
