package macs.ofai.learning.io.internal;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import macs.ofai.learning.io.StorageException;

/**
 * {@link AtomicFiles#moveInto}: a folder renamed into a free place, or over what is there (renamed
 * aside to a hidden sibling and returned), and what was there put back where the new one cannot be
 * renamed in after all.
 */
class MoveIntoTest {
    private static Path folderWith(Path dir, String text) throws IOException {
        Files.createDirectories(dir.resolve("channel"));
        Files.writeString(dir.resolve("channel").resolve("trajectory.xml"), text);
        return dir;
    }

    private static String content(Path dir) throws IOException {
        return Files.readString(dir.resolve("channel").resolve("trajectory.xml"));
    }

    @Test
    void intoAFreePlaceNothingIsRenamedAside(@TempDir Path dir) throws IOException {
        Path from = folderWith(dir.resolve(".set.new-1"), "new");
        Path to = dir.resolve("set");
        assertNull(AtomicFiles.moveInto(from, to));
        assertEquals("new", content(to));
        assertFalse(Files.exists(from, LinkOption.NOFOLLOW_LINKS));
    }

    @Test
    void whatIsThereIsRenamedAsideAndReturned(@TempDir Path dir) throws IOException {
        Path to = folderWith(dir.resolve("set"), "old");
        Path from = folderWith(dir.resolve(".set.new-1"), "new");
        Path aside = AtomicFiles.moveInto(from, to);
        assertNotNull(aside);
        assertEquals("new", content(to));
        assertEquals("old", content(aside));
        assertTrue(aside.getFileName().toString().startsWith(".set.old-"), aside.toString());
        assertEquals(dir, aside.getParent());
    }

    @Test
    void aFileOrAnEmptyFolderInTheWayIsReplacedToo(@TempDir Path dir) throws IOException {
        Path file = dir.resolve("set");
        Files.writeString(file, "not a set");
        Path aside = AtomicFiles.moveInto(folderWith(dir.resolve(".set.new-1"), "new"), file);
        assertNotNull(aside);
        assertEquals("not a set", Files.readString(aside));
        assertEquals("new", content(file));

        Path empty = Files.createDirectory(dir.resolve("empty"));
        Path from = folderWith(dir.resolve(".empty.new-1"), "new");
        Path emptyAside = AtomicFiles.moveInto(from, empty);
        // an empty folder is replaced by the rename itself: nothing was stored there
        assertNull(emptyAside);
        assertEquals("new", content(empty));
    }

    @Test
    void whereTheNewOneCannotBeRenamedInWhatWasThereStays(@TempDir Path dir) throws IOException {
        Path to = folderWith(dir.resolve("set"), "old");
        Path missing = dir.resolve(".set.new-gone");
        StorageException e = assertThrows(StorageException.class, () -> AtomicFiles.moveInto(missing, to));
        assertTrue(e.getMessage().contains(to.toString()), e.getMessage());
        assertEquals("old", content(to));
        try (var s = Files.list(dir)) {
            assertEquals(1, s.count(), "no hidden sibling is left");
        }
    }
}
