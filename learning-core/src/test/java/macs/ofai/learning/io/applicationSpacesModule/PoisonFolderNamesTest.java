package macs.ofai.learning.io.applicationSpacesModule;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Set;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import macs.ofai.learning.data.ApplicationSpacesModule;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.io.IoTestData;
import macs.ofai.learning.io.StorageException;
import macs.ofai.learning.io.internal.FolderNames;

/**
 * Folder names on disk map to exactly one ID each, and names no writer produces are refused
 * naming the folder (issue 10: {@code ts%0099} was stored and broke every later partitioning;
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

    @Test
    void aLowerCaseEscapeBesideTheCanonicalOneIsRefused(@TempDir Path dir) throws Exception {
        Path folder = stored(dir);
        copy(folder.resolve("space/ts%2F03"), folder.resolve("space/ts%2f03"));
        StorageException e = assertThrows(StorageException.class, () -> reader.read(folder));
        assertTrue(e.getFile().endsWith("ts%2f03") && e.getMessage().contains("canonical"), e.getMessage());
    }

    @Test
    void aControlCharacterFolderIsRefusedNamingIt(@TempDir Path dir) throws Exception {
        Path folder = stored(dir);
        copy(folder.resolve("space/ts%2F03"), folder.resolve("space/ts%0099"));
        StorageException e = assertThrows(StorageException.class, () -> reader.read(folder));
        assertTrue(e.getFile().endsWith("ts%0099") && e.getMessage().contains("U+0000"), e.getMessage());
    }

    @Test
    void foldersThatDifferOnlyInNormalisationOrCaseAreRefused(@TempDir Path dir) throws Exception {
        Path folder = stored(dir);
        copy(folder.resolve("space/ts%2F03"), folder.resolve("space/caf\u00e9"));
        copy(folder.resolve("space/ts%2F03"), folder.resolve("space/cafe\u0301"));
        StorageException e = assertThrows(StorageException.class, () -> reader.read(folder));
        assertTrue(e.getMessage().contains("stored twice"), e.getMessage());
        deleteTree(folder.resolve("space/cafe\u0301"));
        ApplicationSpacesModule m = reader.read(folder);
        assertEquals(Set.of("caf\u00e9", "ts/03"), m.getApplicationSpace("space").getTrajectorySetIDs());
        copy(folder.resolve("space/ts%2F03"), folder.resolve("space/CAF\u00c9"));
        e = assertThrows(StorageException.class, () -> reader.read(folder));
        assertTrue(e.getMessage().contains("only in case"), e.getMessage());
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
