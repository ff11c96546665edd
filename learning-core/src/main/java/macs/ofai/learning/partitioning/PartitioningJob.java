package macs.ofai.learning.partitioning;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import macs.ofai.learning.command.CommandLine;
import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.ApplicationSpacesModule;
import macs.ofai.learning.data.Part;
import macs.ofai.learning.io.MediaType;
import macs.ofai.learning.io.OutOfMemoryReport;
import macs.ofai.learning.io.StorageException;
import macs.ofai.learning.io.applicationSpacesModule.ApplicationSpacesModuleFileWriter;
import macs.ofai.learning.io.applicationSpacesModule.ApplicationSpacesModuleReaderFactory;
import macs.ofai.learning.io.applicationSpacesModule.ExistingModule;

/**
 * The partitioning command of spec 5.4 (DESIGN 7):
 * {@code PartitioningModule <ApplicationSpacesModule location> <ApplicationSpace ID>}.
 *
 * <p>Reads the module, partitions the space with a {@link GraphPartitioner} (Part POST), writes
 * SetPartitions.txt, TrajectoryClusters.txt and the dot graphs (see {@link PartitioningOutputs})
 * into the current folder (or {@code --output DIR}), renders them to PNG where Graphviz is
 * installed, and writes {@code <location>_new}: the old data and the new GraphPartitioner, stored
 * under the name {@value #PARTITIONER_NAME}. Progress goes to stderr.
 *
 * <p>{@code <location>_new} appears whole or not at all: it is built beside under a hidden name
 * (unchanged trajectory files hard-linked from {@code <location>}, not copied) and renamed into
 * place, so that a kill at any moment leaves the old {@code _new} or the new one. An existing
 * {@code _new} written by this program is kept as a dated backup
 * {@code <location>_new.backup-<yyyyMMdd-HHmmss>} (or, with {@code --replace}, deleted once the new
 * one is in place); anything else there — a folder that is no module written by this program, a
 * file, a symbolic link — is refused before any work, and never emptied. A staging folder left by
 * a killed run is removed by the next.
 *
 * <p>Exit status: 0 done; 2 bad command line or bad input (the message names the file and line or
 * the parameter; nothing is written); 1 another failure — also running out of memory, reported in
 * one line naming the input and the heap's limit ({@link OutOfMemoryReport}), not as a stack trace.
 */
public final class PartitioningJob {
    /** The name the new partitioner is stored under in the ApplicationSpace. */
    public static final String PARTITIONER_NAME = "GraphPartitioner";

    private static final CommandLine.Option OUTPUT = CommandLine.Option.value("--output", "DIR",
            "where the text, dot and image files go (default: the current folder)").alias("-o");
    private static final CommandLine.Option NO_PNG = CommandLine.Option.flag("--no-png", "no PNGs, even where Graphviz is installed");
    private static final CommandLine.Option REPLACE = CommandLine.Option.flag("--replace",
            "delete an existing <location>_new once the new one is in (default: keep it as <location>_new.backup-<date>)");
    /** The command, declared once: its parsing and usage come from here. */
    static final CommandLine COMMAND = CommandLine.of("PartitioningModule", List.of(OUTPUT, NO_PNG, REPLACE),
            List.of("<ApplicationSpacesModule location>", "<ApplicationSpace ID>"));
    private static final String USAGE = COMMAND.usage("usage: ", "         ") + "\n" + """
              Partitions the ApplicationSpace with the GraphPartitioner (Part POST, spec 5.4) and writes
              SetPartitions.txt, TrajectoryClusters.txt, graph_before_sum_0.dot, graph.dot and dsg_<n>.dot
              into DIR, PNGs where Graphviz is installed, and <location>_new with the old data and the new
              partitioner. An existing <location>_new is kept as <location>_new.backup-<date>, or with
              --replace deleted once the new one is in.
            """ + CommandLine.help(List.of(COMMAND));

    /**
     * What a run produced.
     *
     * @param partitioner the new partitioner
     * @param newLocation {@code <location>_new}
     * @param backup      the dated backup the previous {@code _new} was kept as, or null
     * @param files       the text, dot and image files written
     */
    public record Result(GraphPartitioner partitioner, Path newLocation, Path backup, List<Path> files) { }

    private PartitioningJob() {
    }

    public static void main(String[] args) {
        System.exit(run(args, System.out, System.err));
    }

    /** Runs the command; returns the exit status. */
    public static int run(String[] args, PrintStream out, PrintStream err) {
        CommandLine.Parsed given;
        try {
            given = COMMAND.parse(List.of(args));
        } catch (CommandLine.UsageException e) {
            err.println(e.getMessage() + "\n" + USAGE);
            return 2;
        }
        if (given.help()) {
            out.println(USAGE);
            return 0;
        }
        Path output = Path.of(given.value(OUTPUT.name()).orElse(""));
        boolean png = !given.has(NO_PNG.name());
        ExistingModule ifExists = given.has(REPLACE.name()) ? ExistingModule.REPLACE : ExistingModule.BACKUP;
        List<String> positional = given.arguments();
        String[] stage = {"reading the ApplicationSpacesModule at " + positional.get(0)};
        try {
            Result r = partition(Path.of(positional.get(0)), positional.get(1), output, png, ifExists, line -> {
                stage[0] = stageOf(line, positional.get(0), positional.get(1), stage[0]);
                err.println(line);
            });
            out.println("PartitioningModule: " + r.partitioner().getNumberOfPartitions() + " partitions of '"
                    + positional.get(1) + "'; " + r.files().size() + " files in "
                    + output.toAbsolutePath().normalize() + "; new module at " + r.newLocation()
                    + (r.backup() != null ? "; the previous one kept as " + r.backup() : ""));
            return 0;
        } catch (StorageException | IllegalArgumentException e) {
            err.println("PartitioningModule: " + e.getMessage());
            return 2;
        } catch (IOException | RuntimeException e) {
            err.println("PartitioningModule: failed: " + e);
            return 1;
        } catch (OutOfMemoryError e) {
            err.println("PartitioningModule: " + OutOfMemoryReport.message(stage[0]));
            return 1;
        }
    }

    /** What the job does after printing progress line {@code line}, naming its input. */
    private static String stageOf(String line, String location, String space, String current) {
        if (line.startsWith("read ")) {
            return "partitioning ApplicationSpace '" + space + "' of " + location;
        }
        if (line.startsWith("partitioned ")) {
            return "writing the results of ApplicationSpace '" + space + "' of " + location;
        }
        return current;
    }

    /**
     * Partitions the space {@code spaceID} of the module at {@code location}, keeping an existing
     * {@code <location>_new} as a dated backup; see
     * {@link #partition(Path, String, Path, boolean, ExistingModule, java.util.function.Consumer)}.
     */
    public static Result partition(Path location, String spaceID, Path output, boolean render,
                                   java.util.function.Consumer<String> progress) throws IOException {
        return partition(location, spaceID, output, render, ExistingModule.BACKUP, progress);
    }

    /**
     * Partitions the space {@code spaceID} of the module at {@code location}.
     *
     * @param output   the folder for the text and dot files
     * @param render   whether to render PNGs where Graphviz is installed
     * @param ifExists what to do with a {@code <location>_new} written before by this program
     *                 ({@link ExistingModule#REFUSE} refuses before any work)
     * @param progress where progress lines go
     * @throws StorageException         if the module cannot be read (file and line named), or
     *                                  {@code <location>_new} may not be replaced (checked before
     *                                  any work) or cannot be written
     * @throws IllegalArgumentException if the module has no such space
     */
    public static Result partition(Path location, String spaceID, Path output, boolean render,
                                   ExistingModule ifExists, java.util.function.Consumer<String> progress)
            throws IOException {
        Path loc = location.toAbsolutePath().normalize();
        if (!Files.isDirectory(loc)) {
            throw new StorageException(loc.toString(), -1, "no ApplicationSpacesModule folder at " + location);
        }
        Path newLocation = loc.resolveSibling(loc.getFileName() + "_new");
        ApplicationSpacesModuleFileWriter writer = new ApplicationSpacesModuleFileWriter();
        writer.checkWhole(newLocation, ifExists);
        PartitioningOutputs.checkWritable(output);
        progress.accept("reading " + loc);
        long t0 = System.nanoTime();
        ApplicationSpacesModule module = ApplicationSpacesModuleReaderFactory.getReader(MediaType.FILESYSTEM)
                .read(loc.toString());
        ApplicationSpace space = module.getApplicationSpace(spaceID);
        if (space == null) {
            throw new IllegalArgumentException("parameter ApplicationSpace ID: the module at " + location
                    + " has no ApplicationSpace '" + spaceID + "' (it has " + module.getApplicationSpaceIDs() + ")");
        }
        progress.accept(String.format("read %d TrajectorySets in %.1f s", space.size(), (System.nanoTime() - t0) / 1e9));
        // The module's sets go into _new's staging folder (linked, forced) while the space is partitioned.
        progress.accept("staging " + newLocation + " while partitioning");
        GraphPartitioner p = new GraphPartitioner(Part.POST).onProgress(progress);
        Path backup;
        List<Path> files;
        long t2;
        try (ApplicationSpacesModuleFileWriter.WholeWrite pending = writer.beginWhole(module, newLocation, ifExists)) {
            long t1 = System.nanoTime();
            p.partition(space);
            progress.accept(String.format("partitioned in %.1f s: %d DSGs", (System.nanoTime() - t1) / 1e9,
                    p.getNumberOfPartitions()));
            files = new PartitioningOutputs(progress).write(output, space, p, render);
            space.addPartitioner(PARTITIONER_NAME, p);
            progress.accept("writing " + newLocation);
            t2 = System.nanoTime();
            backup = pending.finish();
        }
        progress.accept(String.format("wrote %s in %.1f s%s", newLocation, (System.nanoTime() - t2) / 1e9,
                backup != null ? "; the previous one is kept as " + backup : ""));
        return new Result(p, newLocation, backup, files);
    }
}
