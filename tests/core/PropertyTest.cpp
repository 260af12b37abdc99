#include "runtime/core/Property.h"

#include <gtest/gtest.h>

using namespace kage::core;

TEST(Property, EveryKindRoundTripsThroughText) {
    std::vector<PropertyValue> values = {true,
                                         42LL,
                                         0.1,
                                         std::string("hello world"),
                                         glm::vec2(1, 2),
                                         glm::vec3(1.5f, -2, 3),
                                         glm::vec4(1, 2, 3, 4),
                                         glm::quat(0.7071068f, 0, 0.7071068f, 0),
                                         Colour{1, 0.5f, 0.25f, 1},
                                         EnumValue{"box"},
                                         AssetPath{"Base/meshes/unit_box.obj"},
                                         ComponentRef{"Player", "Health"}};
    for (const PropertyValue& value : values) {
        std::string text = formatValue(value);
        std::string error;
        auto back = parseValue(kindOf(value), text, &error);
        ASSERT_TRUE(back) << text << ": " << error;
        EXPECT_EQ(*back, value) << text;
    }
}

TEST(Property, ReadsTheThesisVectorSyntax) {
    auto v = parseValue(PropertyKind::Vec3, "(2,2,1)");
    ASSERT_TRUE(v);
    EXPECT_EQ(std::get<glm::vec3>(*v), glm::vec3(2, 2, 1));
    EXPECT_EQ(formatValue(*v), "2 2 1");
}

TEST(Property, ColoursFromHex) {
    auto c = parseValue(PropertyKind::Colour, "#ff0000");
    ASSERT_TRUE(c);
    EXPECT_EQ(std::get<Colour>(*c), (Colour{1, 0, 0, 1}));
    EXPECT_FALSE(parseValue(PropertyKind::Colour, "#ff00zz"));
}

TEST(Property, ReferencesToOwnAndOtherComponents) {
    auto self = parseReference("@this.HealthTransform");
    ASSERT_TRUE(self);
    EXPECT_TRUE(self->isSelf());
    EXPECT_EQ(self->component, "HealthTransform");
    auto other = parseReference("@Player.Health");
    ASSERT_TRUE(other);
    EXPECT_EQ(other->entity, "Player");
    EXPECT_FALSE(parseReference("Player.Health"));
    EXPECT_FALSE(parseReference("@Player"));
    EXPECT_FALSE(parseReference("@Pla yer.Health"));
}

TEST(Property, BadTextGivesReasons) {
    std::string error;
    EXPECT_FALSE(parseValue(PropertyKind::Vec3, "1 2", &error));
    EXPECT_NE(error.find("expected 3 numbers"), std::string::npos);
    EXPECT_FALSE(parseValue(PropertyKind::Bool, "yes", &error));
    EXPECT_FALSE(parseValue(PropertyKind::Int, "1e3", &error));
    EXPECT_FALSE(parseValue(PropertyKind::AssetPath, "/etc/passwd", &error));
    EXPECT_FALSE(parseValue(PropertyKind::Float, "nanx", &error));
}
