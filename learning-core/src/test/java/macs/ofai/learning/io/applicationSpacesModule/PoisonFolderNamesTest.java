package macs.ofai.learning.io.applicationSpacesModule;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.FileTime;
import java.util.List;
import java.util.Set;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import macs.ofai.learning.data.ApplicationSpacesModule;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.io.IoTestData;
import macs.ofai.learning.io.StorageException;
import macs.ofai.learning.io.internal.FolderLocks;
import macs.ofai.learning.io.internal.FolderNames;

/**
 * Folder names on disk map to exactly one ID each, and folders whose names no writer produces are
 * passed over by readers and quarantined by the next write (issue 10: {@code ts%0099} was stored and broke every later partitioning;
 * {@code ts%2f03} and {@code ts%2F03} decoded to one ID; NFC and NFD {@code café} were two sets).
 */
class PoisonFolderNamesTest {
    private final ApplicationSpacesModuleFileWriter writer = new ApplicationSpacesModuleFileWriter();
    private final ApplicationSpacesModuleFileReader reader = new ApplicationSpacesModuleFileReader();

    @Test
    void oneCanonicalEncoding() {
        assertEquals("ts%2F03", FolderNames.encode("ts/03"));
        assertEquals("ts/03", FolderNames.decode("ts%2F03"));
        for (String other : List.of("ts%2f03", "%41ction", "a%20b", "%2e", "x%3a", "%C3%A9t%C3%A9")) {
            IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> FolderNames.decode(other), other);
            assertTrue(e.getMessage().contains("canonical"), e.getMessage());
        }
        assertEquals("été", FolderNames.decode("été"));
        assertThrows(IllegalArgumentException.class, () -> FolderNames.decode("ts%0099"));
        assertEquals("partitioners", FolderNames.decode("%70artitioners", Set.of("partitioners")));
        assertThrows(IllegalArgumentException.class, () -> FolderNames.decode("partitioners2%70", Set.of("partitioners")));
    }

    private Path stored(Path dir) throws Exception {
        Path folder = dir.resolve("module");
        TrajectorySet s = IoTestData.set("ts/03", List.of(IoTestData.doubles("c", 0, 3, 1)), null, null);
        writer.writeTrajectorySet("space", s, folder);
        assertTrue(Files.isDirectory(folder.resolve("space/ts%2F03")));
        return folder;
    }

    /**
     * A stray folder (a name no writer produces) is passed over by the reader, which reads the
     * rest, and moved to {@code <module>.quarantine/} by the next write (issue 28: such a folder
     * must never make the store unreadable).
     */
    private void assertPassedOverAndQuarantined(Path folder, String stray, Set<String> read) throws Exception {
        ApplicationSpacesModule m = reader.read(folder);
        assertEquals(read, m.getApplicationSpace("space").getTrajectorySetIDs());
        assertTrue(Files.isDirectory(folder.resolve("space").resolve(stray)), "a reader moved nothing");
        FolderLocks.forgetPrepared(folder); // the next write comes from a new process, as after a restart
        writer.writeTrajectorySet("space", IoTestData.set("next", List.of(IoTestData.doubles("c", 0, 3, 1)), null, null),
                folder);
        assertFalse(Files.exists(folder.resolve("space").resolve(stray)), stray + " is still in the layout");
        Path quarantine = folder.resolveSibling("module.quarantine");
        try (var s = Files.walk(quarantine)) {
            assertTrue(s.anyMatch(p -> p.endsWith(Path.of("space", stray))
                    && Files.isRegularFile(p.resolve("c/trajectory.xml"))), stray + " not kept whole in " + quarantine);
        }
        Set<String> after = new java.util.TreeSet<>(read);
        after.add("next");
        assertEquals(after, reader.read(folder).getApplicationSpace("space").getTrajectorySetIDs());
    }

    @Test
    void aLowerCaseEscapeBesideTheCanonicalOneIsPassedOver(@TempDir Path dir) throws Exception {
        Path folder = stored(dir);
        copy(folder.resolve("space/ts%2F03"), folder.resolve("space/ts%2f03"));
        assertPassedOverAndQuarantined(folder, "ts%2f03", Set.of("ts/03"));
    }

    @Test
    void aControlCharacterFolderIsPassedOver(@TempDir Path dir) throws Exception {
        Path folder = stored(dir);
        copy(folder.resolve("space/ts%2F03"), folder.resolve("space/ts%0099"));
        assertPassedOverAndQuarantined(folder, "ts%0099", Set.of("ts/03"));
    }

    @Test
    void ofFoldersThatDifferOnlyInNormalisationOrCaseTheOldestIsRead(@TempDir Path dir) throws Exception {
        Path folder = stored(dir);
        copy(folder.resolve("space/ts%2F03"), folder.resolve("space/caf\u00e9"));
        copy(folder.resolve("space/ts%2F03"), folder.resolve("space/cafe\u0301"));
        copy(folder.resolve("space/ts%2F03"), folder.resolve("space/CAF\u00c9"));
        long now = System.currentTimeMillis();
        Files.setLastModifiedTime(folder.resolve("space/caf\u00e9"), FileTime.fromMillis(now - 60_000));
        Files.setLastModifiedTime(folder.resolve("space/cafe\u0301"), FileTime.fromMillis(now - 30_000));
        Files.setLastModifiedTime(folder.resolve("space/CAF\u00c9"), FileTime.fromMillis(now));
        assertEquals(Set.of("caf\u00e9", "ts/03"), reader.read(folder).getApplicationSpace("space").getTrajectorySetIDs());
        assertPassedOverAndQuarantined(folder, "CAF\u00c9", Set.of("caf\u00e9", "ts/03"));
        assertFalse(Files.exists(folder.resolve("space/cafe\u0301")), "the NFD twin is still in the layout");
        assertTrue(Files.exists(folder.resolve("space/caf\u00e9")), "the oldest stays");
    }

    private static void copy(Path from, Path to) throws Exception {
        try (var s = Files.walk(from)) {
            for (Path p : s.toList()) {
                Path t = to.resolve(from.relativize(p).toString());
                if (Files.isDirectory(p)) {
                    Files.createDirectories(t);
                } else {
                    Files.copy(p, t);
                }
            }
        }
    }

    private static void deleteTree(Path p) throws Exception {
        try (var s = Files.walk(p)) {
            for (Path q : s.sorted(java.util.Comparator.reverseOrder()).toList()) {
                Files.delete(q);
            }
        }
    }
}
