package macs.ofai.learning.partitioning;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.TreeMap;
import java.util.stream.Stream;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.ApplicationSpacesModule;
import macs.ofai.learning.demo.DemoData;
import macs.ofai.learning.io.StorageException;
import macs.ofai.learning.io.applicationSpacesModule.ApplicationSpacesModuleFileReader;
import macs.ofai.learning.io.applicationSpacesModule.ApplicationSpacesModuleFileWriter;

/**
 * The findings of issue 10 under "Outputs that are not atomic" (and issue 9's "{@code _new} is
 * replaced silently"), each reproduced against the partitioning command's {@code <location>_new}
 * through interfaces that already existed, so that each fails on the code before the fix
 * (DESIGN 7, 9): what is not a module of this program is refused and never emptied, a symbolic
 * link is never followed for deletion, an existing {@code _new} is kept as a dated backup (or
 * replaced when asked), a killed run's staging folder is removed by the next, and a full disk
 * names the path. The kills themselves are in {@link KilledNewModuleTest}.
 */
class AtomicNewModuleTest {
    private final ApplicationSpacesModuleFileReader reader = new ApplicationSpacesModuleFileReader();

    record Outcome(int status, String err) { }

    private static Outcome run(String... args) {
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        int status = PartitioningJob.run(args, new PrintStream(new ByteArrayOutputStream(), true, StandardCharsets.UTF_8),
                new PrintStream(err, true, StandardCharsets.UTF_8));
        return new Outcome(status, err.toString(StandardCharsets.UTF_8));
    }

    private static Path demo(Path tmp) throws IOException {
        Path demo = tmp.resolve("m/demo");
        PartitioningJobTest.copyTree(PartitioningJobTest.repositoryDemo(), demo);
        return demo;
    }

    /** Every path below {@code root} with the bytes of each file. */
    static TreeMap<String, String> snapshot(Path root) throws IOException {
        TreeMap<String, String> m = new TreeMap<>();
        try (Stream<Path> all = Files.walk(root)) {
            for (Path p : all.toList()) {
                String key = root.relativize(p).toString();
                if (Files.isSymbolicLink(p)) {
                    m.put(key, "-> " + Files.readSymbolicLink(p));
                } else {
                    m.put(key, Files.isRegularFile(p) ? Files.readString(p) : "<dir>");
                }
            }
        }
        return m;
    }

    static ApplicationSpacesModule expectedNew() {
        ApplicationSpacesModule m = DemoData.module();
        GraphPartitioner p = new GraphPartitioner(macs.ofai.learning.data.Part.POST);
        ApplicationSpace a = m.getApplicationSpace(DemoData.SPACE);
        p.partition(a);
        a.addPartitioner(PartitioningJob.PARTITIONER_NAME, p);
        return m;
    }

    @Test
    void aFolderOfSubFoldersAsNewIsRefusedAndKept(@TempDir Path tmp) throws Exception {
        Path demo = demo(tmp);
        Path mine = tmp.resolve("m/demo_new");
        Files.createDirectories(mine.resolve("myresults/run1"));
        Files.writeString(mine.resolve("myresults/run1/result.csv"), "a,b\n1,2\n");
        TreeMap<String, String> before = snapshot(mine);

        Outcome o = run("--no-png", "-o", tmp.resolve("out").toString(), demo.toString(), DemoData.SPACE);
        assertEquals(2, o.status(), o.err());
        assertTrue(o.err().contains(mine.toString()) && o.err().contains("not an ApplicationSpacesModule written by"),
                o.err());
        assertEquals(before, snapshot(mine), "the user's results are untouched");
        assertFalse(Files.exists(tmp.resolve("out/SetPartitions.txt")), "refused before any work");
    }

    @Test
    void aSymbolicLinkAsNewIsNeverFollowed(@TempDir Path tmp) throws Exception {
        Path demo = demo(tmp);
        Path elsewhere = tmp.resolve("elsewhere");
        Files.createDirectories(elsewhere.resolve("myresults/run1"));
        Files.writeString(elsewhere.resolve("myresults/run1/result.csv"), "precious\n");
        Path link = Files.createSymbolicLink(tmp.resolve("m/demo_new"), elsewhere);
        TreeMap<String, String> before = snapshot(elsewhere);

        Outcome o = run("--no-png", "-o", tmp.resolve("out").toString(), demo.toString(), DemoData.SPACE);
        assertEquals(2, o.status(), o.err());
        assertTrue(o.err().contains("symbolic link"), o.err());
        assertEquals(before, snapshot(elsewhere));
        assertTrue(Files.isSymbolicLink(link));

        // also a link to a module written by this program: the link is refused, its target kept
        Files.delete(link);
        Path module = tmp.resolve("elsewhere-module");
        new ApplicationSpacesModuleFileWriter().write(DemoData.module(), module);
        TreeMap<String, String> moduleBefore = snapshot(module);
        Files.createSymbolicLink(link, module);
        o = run("--no-png", "--replace", "-o", tmp.resolve("out").toString(), demo.toString(), DemoData.SPACE);
        assertEquals(2, o.status(), o.err());
        assertEquals(moduleBefore, snapshot(module));
    }

    @Test
    void anExistingNewIsKeptAsADatedBackupOrReplacedWhenAsked(@TempDir Path tmp) throws Exception {
        Path demo = demo(tmp);
        Path out = tmp.resolve("out");
        assertEquals(0, run("--no-png", "-o", out.toString(), demo.toString(), DemoData.SPACE).status());
        Path newer = tmp.resolve("m/demo_new");
        TreeMap<String, String> first = snapshot(newer);

        Outcome o = run("--no-png", "-o", out.toString(), demo.toString(), DemoData.SPACE);
        assertEquals(0, o.status(), o.err());
        List<Path> backups = backups(tmp.resolve("m"));
        assertEquals(1, backups.size(), backups.toString());
        assertTrue(backups.get(0).getFileName().toString().matches("demo_new\\.backup-\\d{8}-\\d{6}(-\\d+)?"));
        assertEquals(first, snapshot(backups.get(0)), "the previous _new is kept byte for byte");
        assertEquals(expectedNew(), reader.read(newer));

        o = run("--no-png", "--replace", "-o", out.toString(), demo.toString(), DemoData.SPACE);
        assertEquals(0, o.status(), o.err());
        assertEquals(1, backups(tmp.resolve("m")).size(), "--replace keeps no backup");
        assertEquals(expectedNew(), reader.read(newer));
        assertEquals(List.of(), hidden(tmp.resolve("m")));
    }

    @Test
    void aStagingFolderOfAKilledRunIsRemovedByTheNext(@TempDir Path tmp) throws Exception {
        Path demo = demo(tmp);
        // what a run killed while writing a new _new leaves: a hidden, partial staging folder
        Path staging = tmp.resolve("m/.demo_new.new-0123456789abcdef");
        Files.createDirectories(staging.resolve("Action A/ts00/Channel A"));
        Files.writeString(staging.resolve("Action A/ts00/Channel A/trajectory.xml"), "<?xml version=\"1.0\"?>\n<Gen");
        // and a temporary output file of the same killed run
        Path out = Files.createDirectories(tmp.resolve("out"));
        Path tmpOut = out.resolve(".SetPartitions.txt.tmp-00000000000000aa");
        Files.writeString(tmpOut, "ts00\t0");

        Outcome o = run("--no-png", "-o", out.toString(), demo.toString(), DemoData.SPACE);
        assertEquals(0, o.status(), o.err());
        assertFalse(Files.exists(staging), "the stale staging folder is gone");
        assertFalse(Files.exists(tmpOut), "the stale temporary output is gone");
        assertEquals(List.of(), hidden(tmp.resolve("m")));
        assertEquals(expectedNew(), reader.read(tmp.resolve("m/demo_new")));
    }

    @Test
    void aFullDiskNamesThePathAndLeavesNothing(@TempDir Path tmp) throws Exception {
        // a real full file system: a 2 MB tmpfs (root only; elsewhere skipped, under CI=true failed)
        Path mount = tmp.resolve("small");
        Files.createDirectories(mount);
        boolean mounted = macs.ofai.learning.io.IoTestData.mountSmallTmpfs(mount);
        if (!mounted && "true".equals(System.getenv("CI"))) {
            fail("CI=true: cannot mount a small tmpfs (needs root and util-linux's mount)");
        }
        assumeTrue(mounted, "cannot mount a small tmpfs (needs root): the full-disk test is skipped");
        try {
            Path source = mount.resolve("big");
            ApplicationSpacesModule m = new ApplicationSpacesModule("big");
            m.addApplicationSpace(macs.ofai.learning.demo.SyntheticSpaces.lift(60, 16, 256, 0.01, 1));
            StorageException e = org.junit.jupiter.api.Assertions.assertThrows(StorageException.class,
                    () -> new ApplicationSpacesModuleFileWriter().write(m, source));
            assertNotNull(e.getFile(), e.getMessage());
            assertTrue(e.getFile().startsWith(source.toString()), e.getMessage());
            assertTrue(e.getMessage().contains("No space left on device"), e.getMessage());
            try (Stream<Path> s = Files.list(mount)) {
                assertEquals(List.of(), s.toList(), "no staging left behind");
            }
        } finally {
            macs.ofai.learning.io.IoTestData.umount(mount);
        }
    }

    static List<Path> backups(Path dir) throws IOException {
        try (Stream<Path> s = Files.list(dir)) {
            return s.filter(p -> p.getFileName().toString().contains(".backup-")).sorted().toList();
        }
    }

    /** The hidden entries (staging and aside folders) in {@code dir}. */
    static List<Path> hidden(Path dir) throws IOException {
        try (Stream<Path> s = Files.list(dir)) {
            return s.filter(p -> p.getFileName().toString().startsWith(".")).sorted().toList();
        }
    }

}
