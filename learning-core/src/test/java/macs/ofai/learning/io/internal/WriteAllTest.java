package macs.ofai.learning.io.internal;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.stream.Stream;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import macs.ofai.learning.io.StorageException;

/**
 * {@link AtomicFiles#writeAll}: several files replaced atomically with their forces shared —
 * all of them where nothing fails, none where a content fails, and in order up to a rename that
 * fails; never a temporary file left behind.
 */
class WriteAllTest {
    private static AtomicFiles.Content text(String s) {
        return out -> out.write(s.getBytes(StandardCharsets.UTF_8));
    }

    /** The names in {@code dir}, sorted. */
    private static List<String> names(Path dir) throws IOException {
        try (Stream<Path> s = Files.list(dir)) {
            return s.map(p -> p.getFileName().toString()).sorted().toList();
        }
    }

    @Test
    void everyFileIsWrittenAndAnOldOneReplaced(@TempDir Path dir) throws IOException {
        Files.writeString(dir.resolve("b.txt"), "old b");
        Path sub = Files.createDirectory(dir.resolve("sub"));
        Map<Path, AtomicFiles.Content> contents = new LinkedHashMap<>();
        contents.put(dir.resolve("a.txt"), text("new a"));
        contents.put(dir.resolve("b.txt"), text("new b"));
        contents.put(sub.resolve("c.dot"), text("digraph c {}"));
        AtomicFiles.writeAll(contents);
        assertEquals("new a", Files.readString(dir.resolve("a.txt")));
        assertEquals("new b", Files.readString(dir.resolve("b.txt")));
        assertEquals("digraph c {}", Files.readString(sub.resolve("c.dot")));
        assertEquals(List.of("a.txt", "b.txt", "sub"), names(dir));
        assertEquals(List.of("c.dot"), names(sub));
    }

    @Test
    void aFailingContentChangesNothing(@TempDir Path dir) throws IOException {
        Files.writeString(dir.resolve("a.txt"), "old a");
        IOException broken = new IOException("the content broke");
        Map<Path, AtomicFiles.Content> contents = new LinkedHashMap<>();
        contents.put(dir.resolve("a.txt"), text("new a"));
        contents.put(dir.resolve("b.txt"), text("new b"));
        contents.put(dir.resolve("c.txt"), out -> {
            out.write('x');
            throw broken;
        });
        contents.put(dir.resolve("d.txt"), text("new d"));
        StorageException e = assertThrows(StorageException.class, () -> AtomicFiles.writeAll(contents));
        assertTrue(e.getMessage().contains("c.txt"), "names the file: " + e.getMessage());
        assertSame(broken, e.getCause());
        assertEquals("old a", Files.readString(dir.resolve("a.txt")));
        assertEquals(List.of("a.txt"), names(dir), "no new file and no temporary one");
    }

    @Test
    void aFailingRenameKeepsThatTargetAndTheOnesAfterIt(@TempDir Path dir) throws IOException {
        Files.writeString(dir.resolve("a.txt"), "old a");
        // a folder with something in it cannot be replaced by a file: the second rename fails
        Path inTheWay = Files.createDirectory(dir.resolve("b.txt"));
        Files.writeString(inTheWay.resolve("keep"), "kept");
        Files.writeString(dir.resolve("c.txt"), "old c");
        Map<Path, AtomicFiles.Content> contents = new LinkedHashMap<>();
        contents.put(dir.resolve("a.txt"), text("new a"));
        contents.put(dir.resolve("b.txt"), text("new b"));
        contents.put(dir.resolve("c.txt"), text("new c"));
        StorageException e = assertThrows(StorageException.class, () -> AtomicFiles.writeAll(contents));
        assertTrue(e.getMessage().contains("b.txt"), e.getMessage());
        assertEquals("new a", Files.readString(dir.resolve("a.txt")), "renamed before the failure");
        assertTrue(Files.isDirectory(inTheWay, LinkOption.NOFOLLOW_LINKS));
        assertEquals("kept", Files.readString(inTheWay.resolve("keep")));
        assertEquals("old c", Files.readString(dir.resolve("c.txt")), "after the failure: as it was");
        assertEquals(List.of("a.txt", "b.txt", "c.txt"), names(dir), "no temporary file left");
    }

    @Test
    void nothingToWriteIsNothingDone(@TempDir Path dir) throws IOException {
        AtomicFiles.writeAll(Map.of());
        assertFalse(Files.list(dir).findAny().isPresent());
    }
}
