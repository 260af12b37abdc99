#pragma once

#include <iterator>
#include <optional>
#include <string_view>

namespace kage::gameplay {

/** A keyboard key by the name an input map writes (`LeftShift`) and its code. */
struct KeyName {
    std::string_view name;
    int code;
};

/**
 * Every key an input map may bind: GLFW's key tokens without `GLFW_KEY_`, in PascalCase
 * (`GLFW_KEY_LEFT_SHIFT` is `LeftShift`, `GLFW_KEY_KP_0` is `Kp0`), and GLFW's key codes, so the
 * game window hands GLFW's codes to the input system unchanged. The gameplay layer includes no
 * GLFW; runtime/app/GameWindow.cpp checks at compile time that these codes are GLFW's.
 */
inline constexpr KeyName kKeyNames[] = {
    {"Space", 32},
    {"Apostrophe", 39},
    {"Comma", 44},
    {"Minus", 45},
    {"Period", 46},
    {"Slash", 47},
    {"0", 48},
    {"1", 49},
    {"2", 50},
    {"3", 51},
    {"4", 52},
    {"5", 53},
    {"6", 54},
    {"7", 55},
    {"8", 56},
    {"9", 57},
    {"Semicolon", 59},
    {"Equal", 61},
    {"A", 65},
    {"B", 66},
    {"C", 67},
    {"D", 68},
    {"E", 69},
    {"F", 70},
    {"G", 71},
    {"H", 72},
    {"I", 73},
    {"J", 74},
    {"K", 75},
    {"L", 76},
    {"M", 77},
    {"N", 78},
    {"O", 79},
    {"P", 80},
    {"Q", 81},
    {"R", 82},
    {"S", 83},
    {"T", 84},
    {"U", 85},
    {"V", 86},
    {"W", 87},
    {"X", 88},
    {"Y", 89},
    {"Z", 90},
    {"LeftBracket", 91},
    {"Backslash", 92},
    {"RightBracket", 93},
    {"GraveAccent", 96},
    {"World1", 161},
    {"World2", 162},
    {"Escape", 256},
    {"Enter", 257},
    {"Tab", 258},
    {"Backspace", 259},
    {"Insert", 260},
    {"Delete", 261},
    {"Right", 262},
    {"Left", 263},
    {"Down", 264},
    {"Up", 265},
    {"PageUp", 266},
    {"PageDown", 267},
    {"Home", 268},
    {"End", 269},
    {"CapsLock", 280},
    {"ScrollLock", 281},
    {"NumLock", 282},
    {"PrintScreen", 283},
    {"Pause", 284},
    {"F1", 290},
    {"F2", 291},
    {"F3", 292},
    {"F4", 293},
    {"F5", 294},
    {"F6", 295},
    {"F7", 296},
    {"F8", 297},
    {"F9", 298},
    {"F10", 299},
    {"F11", 300},
    {"F12", 301},
    {"F13", 302},
    {"F14", 303},
    {"F15", 304},
    {"F16", 305},
    {"F17", 306},
    {"F18", 307},
    {"F19", 308},
    {"F20", 309},
    {"F21", 310},
    {"F22", 311},
    {"F23", 312},
    {"F24", 313},
    {"F25", 314},
    {"Kp0", 320},
    {"Kp1", 321},
    {"Kp2", 322},
    {"Kp3", 323},
    {"Kp4", 324},
    {"Kp5", 325},
    {"Kp6", 326},
    {"Kp7", 327},
    {"Kp8", 328},
    {"Kp9", 329},
    {"KpDecimal", 330},
    {"KpDivide", 331},
    {"KpMultiply", 332},
    {"KpSubtract", 333},
    {"KpAdd", 334},
    {"KpEnter", 335},
    {"KpEqual", 336},
    {"LeftShift", 340},
    {"LeftControl", 341},
    {"LeftAlt", 342},
    {"LeftSuper", 343},
    {"RightShift", 344},
    {"RightControl", 345},
    {"RightAlt", 346},
    {"RightSuper", 347},
    {"Menu", 348},
};

/** The code of a key name (exact spelling), or nullopt. */
constexpr std::optional<int> keyCode(std::string_view name) {
    for (const KeyName& key : kKeyNames)
        if (key.name == name) return key.code;
    return std::nullopt;
}

/** The mouse buttons an input map may bind, by name; the index is GLFW's button number. */
inline constexpr std::string_view kMouseButtonNames[] = {
    "left", "right", "middle", "button4", "button5", "button6", "button7", "button8"};

/** The GLFW button number of a mouse button name, or nullopt. */
constexpr std::optional<int> mouseButtonCode(std::string_view name) {
    for (int i = 0; i < int(std::size(kMouseButtonNames)); ++i)
        if (kMouseButtonNames[i] == name) return i;
    return std::nullopt;
}

} // namespace kage::gameplay
