package macs.ofai.learning.modules.management;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import macs.ofai.learning.io.applicationSpacesModule.ApplicationSpacesModuleFileWriter;
import macs.ofai.learning.modules.it.TestSets;

/**
 * {@code bin/architecture add} reads only what the fed folder holds (issue 28, item 6): a set
 * folder that is a symbolic link out of it, or a {@code trajectory.xml} linked to a file
 * elsewhere ({@code /etc/shadow} was opened), is refused naming the path before anything is added;
 * links that stay inside the folder are followed.
 */
class SetFeederLinksTest {

    @TempDir
    Path dir;

    private Path fed() throws Exception {
        Path module = dir.resolve("module");
        ApplicationSpacesModuleFileWriter w = new ApplicationSpacesModuleFileWriter();
        w.writeTrajectorySet("push", TestSets.of("ts01", 2, 10), module);
        w.writeTrajectorySet("push", TestSets.of("ts02", 2, 10), module);
        w.writeTrajectorySet("other", TestSets.of("elsewhere", 2, 10), dir.resolve("outside"));
        return module.resolve("push");
    }

    @Test
    void aSetFolderLinkedOutOfTheFolderIsRefused() throws Exception {
        Path fed = fed();
        Path link = fed.resolve("elsewhere");
        Files.createSymbolicLink(link, dir.resolve("outside/other/elsewhere"));
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> SetFeeder.setFolders(fed, "push"));
        assertTrue(e.getMessage().contains(link.toString()) && e.getMessage().contains("leads out of")
                && e.getMessage().contains("nothing was added"), e.getMessage());
    }

    @Test
    void aTrajectoryFileLinkedToASystemFileIsRefused() throws Exception {
        Path fed = fed();
        Path file;
        try (var c = Files.list(fed.resolve("ts02"))) {
            file = c.filter(Files::isDirectory).findFirst().orElseThrow().resolve("trajectory.xml");
        }
        Files.delete(file);
        Files.createSymbolicLink(file, Path.of("/etc/shadow"));
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> SetFeeder.setFolders(fed, "push"));
        assertTrue(e.getMessage().contains(file.toString()) && e.getMessage().contains("/etc/shadow"), e.getMessage());
    }

    @Test
    void linksInsideTheFolderAreFollowed() throws Exception {
        Path fed = fed();
        Files.createSymbolicLink(fed.resolve("ts03"), fed.resolve("ts01"));
        assertEquals(List.of("ts01", "ts02", "ts03"),
                SetFeeder.setFolders(fed, "push").stream().map(p -> p.getFileName().toString()).toList());
    }
}
