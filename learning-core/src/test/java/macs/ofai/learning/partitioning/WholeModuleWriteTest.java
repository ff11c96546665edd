package macs.ofai.learning.partitioning;

import static macs.ofai.learning.partitioning.AtomicNewModuleTest.backups;
import static macs.ofai.learning.partitioning.AtomicNewModuleTest.hidden;
import static macs.ofai.learning.partitioning.AtomicNewModuleTest.snapshot;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.TreeMap;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import macs.ofai.learning.data.ApplicationSpacesModule;
import macs.ofai.learning.demo.DemoData;
import macs.ofai.learning.io.StorageException;
import macs.ofai.learning.io.applicationSpacesModule.ApplicationSpacesModuleFileReader;
import macs.ofai.learning.io.applicationSpacesModule.ApplicationSpacesModuleFileWriter;
import macs.ofai.learning.io.applicationSpacesModule.ExistingModule;

/**
 * {@link ApplicationSpacesModuleFileWriter#writeWhole} as the partitioning command uses it: refusal
 * before any work, what a kill between the two renames leaves (the old module, read in its place)
 * and how the next run recovers it, and a file at the target.
 */
class WholeModuleWriteTest {
    private final ApplicationSpacesModuleFileReader reader = new ApplicationSpacesModuleFileReader();

    private static int run(String... args) {
        return PartitioningJob.run(args, new PrintStream(new ByteArrayOutputStream(), true, StandardCharsets.UTF_8),
                new PrintStream(new ByteArrayOutputStream(), true, StandardCharsets.UTF_8));
    }

    private static Path demo(Path tmp) throws java.io.IOException {
        Path demo = tmp.resolve("m/demo");
        PartitioningJobTest.copyTree(PartitioningJobTest.repositoryDemo(), demo);
        return demo;
    }

    @Test
    void refuseLeavesAnExistingNewAsItIs(@TempDir Path tmp) throws Exception {
        Path demo = demo(tmp);
        assertEquals(0, run("--no-png", "-o", tmp.resolve("out").toString(), demo.toString(), DemoData.SPACE));
        Path newer = tmp.resolve("m/demo_new");
        TreeMap<String, String> before = snapshot(newer);
        StorageException e = assertThrows(StorageException.class,
                () -> PartitioningJob.partition(demo, DemoData.SPACE, tmp.resolve("out2"), false, ExistingModule.REFUSE,
                        line -> { }));
        assertEquals(newer.toString(), e.getFile());
        assertEquals(before, snapshot(newer));
        assertFalse(Files.exists(tmp.resolve("out2")), "refused before any work");
    }


    @Test
    void aKillBetweenTheRenamesStillReadsTheOldModuleAndTheNextRunRecovers(@TempDir Path tmp) throws Exception {
        Path demo = demo(tmp);
        assertEquals(0, run("--no-png", "-o", tmp.resolve("out").toString(), demo.toString(), DemoData.SPACE));
        Path newer = tmp.resolve("m/demo_new");
        ApplicationSpacesModule old = reader.read(newer);
        // a run killed after renaming the old _new aside, before renaming its new one in
        Path aside = tmp.resolve("m/.demo_new.keep-00000000000000ff");
        Files.move(newer, aside);
        Files.createDirectories(tmp.resolve("m/.demo_new.new-00000000000000fe/Action A"));
        assertEquals(old, reader.read(newer), "readers read the aside module in its place");

        assertEquals(0, run("--no-png", "-o", tmp.resolve("out").toString(), demo.toString(), DemoData.SPACE));
        assertEquals(List.of(), hidden(tmp.resolve("m")));
        List<Path> backups = backups(tmp.resolve("m"));
        assertEquals(1, backups.size(), "the old module, put back and then kept by this run: " + backups);
        assertEquals(List.copyOf(old.getApplicationSpaces()), List.copyOf(reader.read(backups.get(0)).getApplicationSpaces()));
        assertEquals(AtomicNewModuleTest.expectedNew(), reader.read(newer));
    }


    @Test
    void theWriterRefusesAFileAsTarget(@TempDir Path tmp) throws Exception {
        Path file = tmp.resolve("demo_new");
        Files.writeString(file, "mine");
        StorageException e = assertThrows(StorageException.class,
                () -> new ApplicationSpacesModuleFileWriter().writeWhole(DemoData.module(), file, ExistingModule.REPLACE));
        assertEquals(file.toString(), e.getFile());
        assertEquals("mine", Files.readString(file));
    }
}
