package macs.ofai.learning.esgm;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.api.Test;

class IdlStandardiserTest {

    @Test
    void movesTheDefinitionToTheForwardDeclaration() {
        String idl = "module m {\n  struct A; // fwd\n  typedef sequence<A> ASeq;\n  struct F { ASeq a; };\n"
                + "  /** doc */\n  struct A {\n    long x;\n  };\n};\n";
        String out = IdlStandardiser.standardise(idl);
        assertEquals("module m {\n  /** doc */\n  struct A {\n    long x;\n  };\n  typedef sequence<A> ASeq;\n"
                + "  struct F { ASeq a; };\n};\n", out);
    }

    @Test
    void theProjectsValueIdlHasTheSpecsForwardDeclarationAndItsCopyHasNone() throws Exception {
        Path value = Path.of(System.getProperty("macs.root", ".."), "idl", "value.idl");
        String idl = Files.readString(value);
        assertTrue(idl.matches("(?s).*struct AttributeValuePair; // forward declaration\\s*\\n\\s*"
                + "typedef sequence<AttributeValuePair> AttributeValuePairSeq;\\s*\\n\\s*struct EntityFrame \\{"
                + "\\s*string name;\\s*AttributeValuePairSeq attributes;\\s*\\};.*"), "spec 4.1's six lines");
        String copy = IdlStandardiser.standardise(idl);
        assertFalse(copy.contains("struct AttributeValuePair;"));
        assertTrue(copy.indexOf("struct AttributeValuePair {") < copy.indexOf("typedef sequence<AttributeValuePair>"));
        // Same declarations, only moved: the same lines, in another order.
        assertEquals(idl.lines().filter(l -> !l.strip().startsWith("struct AttributeValuePair;")).sorted().toList(),
                copy.lines().sorted().toList());
    }
}
