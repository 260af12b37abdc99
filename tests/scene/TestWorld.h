#pragma once

#include "runtime/core/Text.h"
#include "runtime/engine/Engine.h"
#include "runtime/io/Xml.h"
#include "runtime/scene/EntityManager.h"
#include "runtime/scene/Registry.h"
#include "runtime/scene/Template.h"

#include <gtest/gtest.h>

namespace kage::test {

/** Registries with the built-in modules and a template library filled from XML snippets. */
struct TestWorld {
    scene::Registries registries;
    scene::TemplateLibrary templates{registries};

    TestWorld() { engine::registerBuiltinModules(registries); }

    void addTemplate(const std::string& package, const std::string& xml) {
        core::Diagnostics d;
        auto document = io::parseXml(xml, package + ".ktemplate", d);
        ASSERT_TRUE(document) << d.toString();
        auto t = scene::templateFromXml(*document, package, d);
        ASSERT_TRUE(t) << d.toString();
        templates.put(std::move(*t));
    }
};

} // namespace kage::test
