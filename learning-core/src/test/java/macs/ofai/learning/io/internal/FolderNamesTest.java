package macs.ofai.learning.io.internal;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.HashSet;
import java.util.Random;
import java.util.Set;

import org.junit.jupiter.api.Test;

import macs.ofai.learning.data.Identifiers;
import macs.ofai.learning.io.IoTestData;

/** IDs become safe, reversible folder names. */
class FolderNamesTest {

    @Test
    void handPickedEncodings() {
        assertEquals("Action A", FolderNames.encode("Action A"));
        assertEquals("ünïcödé ✓", FolderNames.encode("ünïcödé ✓"));
        assertEquals("a%2Fb", FolderNames.encode("a/b"));
        assertEquals("a%5Cb", FolderNames.encode("a\\b"));
        assertEquals("%2E", FolderNames.encode("."));
        assertEquals("%2E.", FolderNames.encode(".."));
        assertEquals("%2E.%2Fx", FolderNames.encode("../x"));
        assertEquals("%2Ehidden", FolderNames.encode(".hidden"));
        assertEquals("100%25", FolderNames.encode("100%"));
        assertEquals("%00%0A%09%7F%C2%85", FolderNames.encode("\u0000\n\t\u007f\u0085"));
        assertEquals("%3A%2A%3F%22%3C%3E%7C", FolderNames.encode(":*?\"<>|"));
        assertEquals(" spaced ", FolderNames.encode(" spaced "));
        assertEquals("%70artitioners", FolderNames.encode("partitioners", Set.of("partitioners")));
        assertEquals("%50ARTITIONERS", FolderNames.encode("PARTITIONERS", Set.of("partitioners")));
        assertEquals("partitioners2", FolderNames.encode("partitioners2", Set.of("partitioners")));
    }

    @Test
    void decodingIsTheInverseOnRandomStrings() {
        Random r = new Random(3);
        String alphabet = "ab ./\\%:*?\"<>|\u0000\u0001\n\tü✓😀.";
        Set<String> names = new HashSet<>();
        for (int i = 0; i < 20_000; i++) {
            StringBuilder sb = new StringBuilder();
            int n = 1 + r.nextInt(12);
            while (sb.length() < n) {
                int k = r.nextInt(alphabet.length());
                char c = alphabet.charAt(k);
                if (Character.isHighSurrogate(c)) {
                    sb.append(c).append(alphabet.charAt(k + 1));
                } else if (!Character.isLowSurrogate(c)) {
                    sb.append(c);
                }
            }
            String id = sb.toString();
            String name = FolderNames.encode(id, Set.of("partitioners"));
            if (Identifiers.isValid(id)) {
                assertEquals(id, FolderNames.decode(name, Set.of("partitioners")), id);
            } else {
                // names of IDs with control characters are refused: such IDs cannot be stored
                assertThrows(IllegalArgumentException.class, () -> FolderNames.decode(name, Set.of("partitioners")), id);
            }
            assertFalse(name.contains("/") || name.contains("\\") || name.indexOf(0) >= 0, name);
            assertFalse(name.startsWith("."), name);
            assertNotEquals("..", name);
            Path p = Path.of("/base").resolve(name).normalize();
            assertEquals(Path.of("/base"), p.getParent(), "one level below the base: " + name);
            assertTrue(names.add(name) || names.contains(name));
        }
    }

    @Test
    void distinctIdsGetDistinctNames() {
        Set<String> seen = new HashSet<>();
        for (String id : IoTestData.AWKWARD_IDS) {
            assertTrue(seen.add(FolderNames.encode(id, Set.of("partitioners"))), id);
        }
    }

    @Test
    void badInputIsRefused() {
        assertThrows(IllegalArgumentException.class, () -> FolderNames.encode(""));
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> FolderNames.encode("x".repeat(201)));
        assertTrue(e.getMessage().contains("too long"), e.getMessage());
        assertThrows(IllegalArgumentException.class, () -> FolderNames.encode("ü".repeat(101)));
        assertThrows(IllegalArgumentException.class, () -> FolderNames.encode("lone \ud800 surrogate"));
        assertTrue(assertThrows(IllegalArgumentException.class, () -> FolderNames.decode("50%"))
                .getMessage().contains("two hex digits"));
        assertThrows(IllegalArgumentException.class, () -> FolderNames.decode("%G0"));
        assertTrue(assertThrows(IllegalArgumentException.class, () -> FolderNames.decode("%C3"))
                .getMessage().contains("not UTF-8"));
    }
}
