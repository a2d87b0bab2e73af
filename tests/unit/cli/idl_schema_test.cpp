#include "kestrel/cli/idl_schema.hpp"

#include <gtest/gtest.h>

using kestrel::cli::FieldType;
using kestrel::cli::Schema;

TEST(IdlSchema, ParsesStructsSequencesArraysAndKeys) {
  Schema s;
  s.add_idl("t.idl", R"(
    // comment
    #include "x.idl"
    module a { module msg {
      module Thing_Constants { const uint8 ONE = 1; };
      struct Thing {
        @key string name;
        double k[9];
        sequence<b::msg::Other> others;
        sequence<uint8, 16> bounded;
        unsigned long long big;
        @default (value=1.0) double w;
      };
    }; };
  )");
  const auto* t = s.find("a/msg/Thing");
  ASSERT_NE(t, nullptr);
  ASSERT_EQ(t->fields.size(), 6u);
  EXPECT_TRUE(t->fields[0].key);
  EXPECT_EQ(t->fields[0].type.kind, FieldType::Kind::String);
  EXPECT_EQ(t->fields[1].type.array_size, 9);
  EXPECT_EQ(t->fields[2].type.kind, FieldType::Kind::Struct);
  EXPECT_EQ(t->fields[2].type.name, "b::msg::Other");
  EXPECT_TRUE(t->fields[2].type.sequence);
  EXPECT_TRUE(t->fields[3].type.sequence);
  EXPECT_EQ(t->fields[4].type.name, "unsigned long long");
  EXPECT_EQ(kestrel::cli::primitive_size(t->fields[4].type.name), 8);
  EXPECT_FALSE(t->fields[5].key);
}

TEST(IdlSchema, SyntaxErrorNamesFileAndLine) {
  Schema s;
  try {
    s.add_idl("bad.idl", "module a {\n  struct X {\n    double x\n  };\n};\n");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "bad.idl:4: expected ';', got '}'");
  }
}

TEST(IdlSchema, EveryEmbeddedFileParsesAndEveryFieldTypeResolves) {
  Schema s = Schema::embedded();
  EXPECT_GE(s.size(), 36u);
  for (const char* name : {"sensor_msgs/msg/Image", "nav_msgs/msg/Odometry", "kestrel_msgs/msg/Health",
                           "kestrel_msgs/msg/SimTruth", "sensor_msgs/msg/CameraInfo"}) {
    const auto* def = s.find(name);
    ASSERT_NE(def, nullptr) << name;
    for (const auto& f : def->fields) {
      if (f.type.kind == FieldType::Kind::Struct) EXPECT_NE(s.find(f.type.name), nullptr) << name << "." << f.name;
    }
  }
  const auto* health = s.find("kestrel_msgs/msg/Health");
  ASSERT_NE(health, nullptr);
  EXPECT_EQ(health->fields[1].name, "component_name");
  EXPECT_TRUE(health->fields[1].key);
}
