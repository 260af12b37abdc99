#pragma once

#include <QString>

#include <string>

namespace kage::studio {

/**
 * The studio's one pair of string converters: the runtime speaks UTF-8 `std::string`, Qt speaks
 * `QString`. Every studio layer uses these instead of its own copy.
 * \code
 * label->setText(toQt(entity.name));
 * document.renameEntity(toStd(edit->text()));
 * \endcode
 */
inline QString toQt(const std::string& text) {
    return QString::fromStdString(text);
}
inline std::string toStd(const QString& text) {
    return text.toStdString();
}

} // namespace kage::studio
