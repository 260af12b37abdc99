#include "editor/ui/PropertyEditors.h"

#include "runtime/core/Property.h"
#include "runtime/io/PackageFileSystem.h"

#include <QCheckBox>
#include <QColorDialog>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QToolButton>

#include <glm/gtc/quaternion.hpp>

#include <cmath>
#include <limits>

namespace kage::studio::ui {

namespace {

/** Base of the editors: lays out its widgets in a row and tells drags from separate edits. */
class RowEditor : public PropertyEditor {
public:
    explicit RowEditor(QWidget* parent) : PropertyEditor(parent), m_layout(new QHBoxLayout(this)) {
        m_layout->setContentsMargins(0, 0, 0, 0);
        m_layout->setSpacing(2);
    }

protected:
    /** Changes of one editor less than a second apart (arrows held, wheel turned) are one step. */
    void report(const QString& text) {
        bool merge = m_lastEdit.isValid() && m_lastEdit.elapsed() < 1000;
        m_lastEdit.start();
        Q_EMIT edited(text, merge);
    }
    void reportEach(const QStringList& texts) {
        bool merge = m_lastEdit.isValid() && m_lastEdit.elapsed() < 1000;
        m_lastEdit.start();
        Q_EMIT editedEach(texts, merge);
    }
    QHBoxLayout* m_layout;

private:
    QElapsedTimer m_lastEdit;
};

std::optional<core::PropertyValue> parse(const QString& text, core::PropertyKind kind) {
    return core::parseValue(kind, text.toStdString());
}

QString number(double value) {
    return QString::number(value, 'g', 9);
}

QDoubleSpinBox* makeSpin(const scene::PropertyDesc& desc, QWidget* parent, int decimals = 3) {
    auto* spin = new QDoubleSpinBox(parent);
    // Enough decimals that the range survives the spin box's rounding (scale's minimum is 0.0001).
    for (std::optional<double> bound : {desc.min, desc.max})
        if (bound && *bound != 0.0 && std::abs(*bound) < 1.0)
            decimals = std::max(decimals, int(std::ceil(-std::log10(std::abs(*bound)) - 1e-9)));
    spin->setDecimals(decimals);
    spin->setRange(desc.min.value_or(-1e9), desc.max.value_or(1e9));
    spin->setSingleStep(0.1);
    spin->setKeyboardTracking(false); // typing commits on Enter or focus out, not per keystroke
    spin->setToolTip(QString::fromStdString(desc.doc));
    spin->setMinimumWidth(40);
    return spin;
}

class BoolEditor : public RowEditor {
public:
    BoolEditor(QWidget* parent) : RowEditor(parent), m_box(new QCheckBox(this)) {
        m_layout->addWidget(m_box);
        m_layout->addStretch();
        connect(m_box, &QCheckBox::stateChanged, this, [this](int state) {
            if (state == Qt::PartiallyChecked) return;
            if (m_box->isTristate()) { // a click on "mixed" sets every selected entity
                QSignalBlocker block(m_box);
                m_box->setTristate(false);
            }
            Q_EMIT edited(state == Qt::Checked ? "true" : "false", false);
        });
    }
    void setValueText(const QString& text) override {
        clearMixed();
        QSignalBlocker block(m_box);
        m_box->setTristate(false);
        m_box->setChecked(text == "true");
    }
    /** Mixed: the box is partially checked. */
    void setMixedValues(const QStringList& values) override {
        PropertyEditor::setMixedValues(values);
        QSignalBlocker block(m_box);
        m_box->setTristate(true);
        m_box->setCheckState(Qt::PartiallyChecked);
    }

private:
    QCheckBox* m_box;
};

class IntEditor : public RowEditor {
public:
    IntEditor(const scene::PropertyDesc& desc, QWidget* parent)
        : RowEditor(parent), m_spin(new QSpinBox(this)) {
        auto bound = [](std::optional<double> v, int fallback) {
            return v ? int(std::clamp(*v, -2e9, 2e9)) : fallback;
        };
        m_spin->setRange(bound(desc.min, -1000000000), bound(desc.max, 1000000000));
        m_spin->setKeyboardTracking(false);
        m_layout->addWidget(m_spin, 1);
        connect(m_spin, qOverload<int>(&QSpinBox::valueChanged), this,
                [this](int value) { report(QString::number(value)); });
    }
    void setValueText(const QString& text) override {
        clearMixed();
        QSignalBlocker block(m_spin);
        m_spin->setValue(text.toInt());
    }

private:
    QSpinBox* m_spin;
};

/** float, vec2, vec3, vec4: one ranged spin box per component. */
class VectorEditor : public RowEditor {
public:
    VectorEditor(const scene::PropertyDesc& desc, int size, QWidget* parent) : RowEditor(parent) {
        for (int i = 0; i < size; ++i) {
            QDoubleSpinBox* spin = makeSpin(desc, this);
            m_spins.push_back(spin);
            m_layout->addWidget(spin, 1);
            connect(spin, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
                    [this, i](double value) { changed(i, value); });
        }
    }
    void setValueText(const QString& text) override {
        clearMixed();
        m_values.clear();
        show(text);
    }
    /** Mixed: the first value shown; an edit of one spin box changes that component only. */
    void setMixedValues(const QStringList& values) override {
        PropertyEditor::setMixedValues(values);
        m_values = values;
    }

private:
    static QStringList partsOf(const QString& text, int size) {
        QStringList parts = text.simplified().split(' ', Qt::SkipEmptyParts);
        while (parts.size() < size)
            parts << QStringLiteral("0");
        return parts.mid(0, size);
    }
    void show(const QString& text) {
        QStringList parts = partsOf(text, int(m_spins.size()));
        for (int i = 0; i < int(m_spins.size()); ++i) {
            QSignalBlocker block(m_spins[std::size_t(i)]);
            m_spins[std::size_t(i)]->setValue(parts[i].toDouble());
        }
    }
    void changed(int index, double value) {
        if (!isMixed() || m_values.isEmpty()) {
            report(text());
            return;
        }
        QStringList texts;
        for (const QString& each : m_values) {
            QStringList parts = partsOf(each, int(m_spins.size()));
            parts[index] = number(value);
            texts << parts.join(' ');
        }
        reportEach(texts);
    }
    QString text() const {
        QStringList parts;
        for (QDoubleSpinBox* spin : m_spins)
            parts << number(spin->value());
        return parts.join(' ');
    }
    std::vector<QDoubleSpinBox*> m_spins;
    QStringList m_values; // the selection's values while mixed
};

/** A quaternion (w x y z in files) shown and edited as Euler angles in degrees. */
class QuatEditor : public RowEditor {
public:
    QuatEditor(const scene::PropertyDesc& desc, QWidget* parent) : RowEditor(parent) {
        scene::PropertyDesc angles = desc;
        angles.min = -360;
        angles.max = 360;
        for (int i = 0; i < 3; ++i) {
            QDoubleSpinBox* spin = makeSpin(angles, this, 2);
            spin->setSuffix(QStringLiteral("°"));
            spin->setSingleStep(5);
            spin->setToolTip(QStringLiteral("%1 (Euler angle about %2, degrees)")
                                 .arg(QString::fromStdString(desc.doc), QString(QChar("XYZ"[i]))));
            m_spins[i] = spin;
            m_layout->addWidget(spin, 1);
            connect(spin, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
                    [this, i](double value) {
                        if (!isMixed() || m_values.isEmpty()) {
                            glm::vec3 degrees(m_spins[0]->value(), m_spins[1]->value(),
                                              m_spins[2]->value());
                            report(format(degrees));
                            return;
                        }
                        // Each entity keeps its other two angles.
                        QStringList texts;
                        for (const QString& each : m_values) {
                            glm::vec3 degrees = anglesOf(each);
                            degrees[i] = float(value);
                            texts << format(degrees);
                        }
                        reportEach(texts);
                    });
        }
    }
    void setValueText(const QString& text) override {
        clearMixed();
        m_values.clear();
        glm::vec3 degrees = anglesOf(text);
        for (int i = 0; i < 3; ++i) {
            QSignalBlocker block(m_spins[i]);
            m_spins[i]->setValue(degrees[i]);
        }
    }
    void setMixedValues(const QStringList& values) override {
        PropertyEditor::setMixedValues(values);
        m_values = values;
    }

private:
    static glm::vec3 anglesOf(const QString& text) {
        auto value = parse(text, core::PropertyKind::Quat);
        glm::vec3 degrees(0);
        if (value) degrees = glm::degrees(glm::eulerAngles(std::get<glm::quat>(*value)));
        for (int i = 0; i < 3; ++i) {
            // -0 and 1e-6 noise would look like edits that never happened.
            float d = std::round(degrees[i] * 100.0f) / 100.0f;
            degrees[i] = d == 0.0f ? 0.0f : d;
        }
        return degrees;
    }
    static QString format(const glm::vec3& degrees) {
        return QString::fromStdString(core::formatValue(glm::quat(glm::radians(degrees))));
    }
    QDoubleSpinBox* m_spins[3] = {};
    QStringList m_values; // the selection's values while mixed
};

class EnumEditor : public RowEditor {
public:
    EnumEditor(const scene::PropertyDesc& desc, QWidget* parent)
        : RowEditor(parent), m_combo(new QComboBox(this)) {
        for (const std::string& value : desc.enumValues)
            m_combo->addItem(QString::fromStdString(value));
        m_layout->addWidget(m_combo, 1);
        connect(m_combo, &QComboBox::textActivated, this,
                [this](const QString& text) { Q_EMIT edited(text, false); });
    }
    void setValueText(const QString& text) override {
        clearMixed();
        QSignalBlocker block(m_combo);
        m_combo->setCurrentText(text);
    }

private:
    QComboBox* m_combo;
};

class ColourEditor : public RowEditor {
public:
    ColourEditor(QWidget* parent) : RowEditor(parent), m_button(new QPushButton(this)) {
        m_layout->addWidget(m_button, 1);
        connect(m_button, &QPushButton::clicked, this, [this] {
            QColor chosen = QColorDialog::getColor(m_colour, this, tr("Colour"),
                                                   QColorDialog::ShowAlphaChannel);
            if (!chosen.isValid()) return;
            core::Colour c{float(chosen.redF()), float(chosen.greenF()), float(chosen.blueF()),
                           float(chosen.alphaF())};
            Q_EMIT edited(QString::fromStdString(core::formatValue(c)), false);
        });
    }
    void setValueText(const QString& text) override {
        clearMixed();
        auto value = parse(text, core::PropertyKind::Colour);
        core::Colour c = value ? std::get<core::Colour>(*value) : core::Colour{};
        m_colour = QColor::fromRgbF(std::clamp(c.r, 0.f, 1.f), std::clamp(c.g, 0.f, 1.f),
                                    std::clamp(c.b, 0.f, 1.f), std::clamp(c.a, 0.f, 1.f));
        m_button->setText(text);
        m_button->setStyleSheet(
            QStringLiteral("background-color: %1; color: %2")
                .arg(m_colour.name(), m_colour.lightnessF() > 0.5 ? "black" : "white"));
    }

private:
    QPushButton* m_button;
    QColor m_colour;
};

/** string, reference, custom types, and assets (with a picker of the project's package files). */
class TextEditor : public RowEditor {
public:
    TextEditor(const scene::PropertyDesc& desc, QWidget* parent)
        : RowEditor(parent), m_edit(new QLineEdit(this)) {
        m_edit->setToolTip(QString::fromStdString(desc.doc));
        m_layout->addWidget(m_edit, 1);
        connect(m_edit, &QLineEdit::editingFinished, this, [this] {
            if (m_edit->text() != m_shown) Q_EMIT edited(m_edit->text(), false);
        });
    }
    void setValueText(const QString& text) override {
        clearMixed();
        m_shown = text;
        m_edit->setText(text);
        m_edit->setPlaceholderText({});
    }
    void setMixedValues(const QStringList& values) override {
        PropertyEditor::setMixedValues(values);
        m_shown.clear();
        m_edit->clear(); // typing a value sets it on every selected entity
        m_edit->setPlaceholderText(tr("(mixed)"));
    }
    /** A "…" button offering `choices()` (asked when clicked) in a list. */
    void addPicker(std::function<QStringList()> choices, const QString& title, const QString& tip) {
        auto* pick = new QToolButton(this);
        pick->setText(QStringLiteral("…"));
        pick->setObjectName(QStringLiteral("picker"));
        pick->setToolTip(tip);
        m_layout->addWidget(pick);
        connect(pick, &QToolButton::clicked, this, [this, choices, title] {
            QStringList list = choices();
            bool ok = false;
            QString chosen = QInputDialog::getItem(
                this, title, title, list, std::max<int>(0, int(list.indexOf(m_shown))), false, &ok);
            if (ok && chosen != m_shown) Q_EMIT edited(chosen, false);
        });
    }

private:
    QLineEdit* m_edit;
    QString m_shown;
};

} // namespace

void PropertyEditor::setMixedValues(const QStringList& values) {
    if (!values.isEmpty()) setValueText(values.front());
    m_mixed = true;
    setToolTip(tr("Mixed values:\n%1").arg(values.join(QLatin1Char('\n'))));
    setStyleSheet(QStringLiteral(
        "QAbstractSpinBox, QLineEdit, QComboBox { font-style: italic; color: #b06000; }"));
}

void PropertyEditor::clearMixed() {
    if (!m_mixed) return;
    m_mixed = false;
    setToolTip({});
    setStyleSheet({});
}

QStringList assetFoldersFor(const scene::PropertyDesc& desc) {
    struct Kind {
        const char* folder;
        std::initializer_list<const char*> words;
    };
    static const Kind kinds[] = {
        {"meshes", {"mesh", ".obj", "gltf"}},
        {"materials", {"material", ".kmaterial"}},
        {"textures", {"texture", "image", ".png"}},
        {"sounds", {"sound", "music", ".wav", ".ogg"}},
        {"behaviours", {".ssmap", "behaviour table"}},
        {"scripts", {"script", "lua"}},
        {"shaders", {"shader", "glsl"}},
    };
    // The property's name says it best (`material` of a Mesh is a material); else its description.
    for (const QString& text : {QString::fromStdString(desc.name).toLower(),
                                QString::fromStdString(desc.doc).toLower()}) {
        QStringList folders;
        for (const Kind& kind : kinds)
            for (const char* word : kind.words)
                if (text.contains(QLatin1String(word))) {
                    folders << QString::fromLatin1(kind.folder);
                    break;
                }
        if (!folders.isEmpty()) return folders;
    }
    return {};
}

QStringList assetChoices(const scene::PropertyDesc& desc, const io::PackageFileSystem& files,
                         const std::vector<std::string>& packages) {
    QStringList folders = assetFoldersFor(desc);
    if (folders.isEmpty())
        folders = QStringList{"meshes",  "materials",  "textures", "sounds",
                              "scripts", "behaviours", "shaders",  "scenes"};
    // Only files of the project's own packages can be chosen: an asset never leaves them.
    QStringList choices{QString()};
    for (const std::string& package : packages)
        for (const QString& folder : folders)
            for (const std::string& path : files.list(package + "/" + folder.toStdString(), {}))
                choices << QString::fromStdString(path);
    return choices;
}

PropertyEditor* createPropertyEditor(const scene::PropertyDesc& desc,
                                     const scene::PropertyTypeRegistry& types,
                                     const io::PackageFileSystem& files,
                                     const std::vector<std::string>& packages, QWidget* parent,
                                     ReferenceSource references) {
    const scene::PropertyType* type = types.find(desc.type);
    core::PropertyKind kind = type ? type->kind : core::PropertyKind::Custom;
    switch (kind) {
    case core::PropertyKind::Bool:
        return new BoolEditor(parent);
    case core::PropertyKind::Int:
        return new IntEditor(desc, parent);
    case core::PropertyKind::Float:
        return new VectorEditor(desc, 1, parent);
    case core::PropertyKind::Vec2:
        return new VectorEditor(desc, 2, parent);
    case core::PropertyKind::Vec3:
        return new VectorEditor(desc, 3, parent);
    case core::PropertyKind::Vec4:
        return new VectorEditor(desc, 4, parent);
    case core::PropertyKind::Quat:
        return new QuatEditor(desc, parent);
    case core::PropertyKind::Enum:
        return new EnumEditor(desc, parent);
    case core::PropertyKind::Colour:
        return new ColourEditor(parent);
    case core::PropertyKind::AssetPath: {
        auto* editor = new TextEditor(desc, parent);
        QStringList folders = assetFoldersFor(desc);
        // Listed when the picker opens: files added since the editor was built are offered too.
        const io::PackageFileSystem* fileSystem = &files;
        editor->addPicker(
            [desc, fileSystem, packages] { return assetChoices(desc, *fileSystem, packages); },
            PropertyEditor::tr("Choose asset"),
            folders.isEmpty() ? PropertyEditor::tr("Choose a file from the project's packages")
                              : PropertyEditor::tr("Choose a file from the project's packages (%1)")
                                    .arg(folders.join(QStringLiteral(", "))));
        return editor;
    }
    case core::PropertyKind::Reference: {
        auto* editor = new TextEditor(desc, parent);
        if (references)
            editor->addPicker(references, PropertyEditor::tr("Choose entity and component"),
                              PropertyEditor::tr(
                                  "Choose an entity's component (@Entity.Component) or one of this "
                                  "entity's (@this.Component)"));
        return editor;
    }
    default:
        return new TextEditor(desc, parent);
    }
}

} // namespace kage::studio::ui
