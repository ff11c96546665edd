package macs.ofai.learning.partitioning;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.ApplicationSpacesModule;
import macs.ofai.learning.data.Part;
import macs.ofai.learning.io.MediaType;
import macs.ofai.learning.io.OutOfMemoryReport;
import macs.ofai.learning.io.StorageException;
import macs.ofai.learning.io.applicationSpacesModule.ApplicationSpacesModuleReaderFactory;
import macs.ofai.learning.io.applicationSpacesModule.ApplicationSpacesModuleWriterFactory;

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
 * <p>Exit status: 0 done; 2 bad command line or bad input (the message names the file and line or
 * the parameter; nothing is written); 1 another failure — also running out of memory, reported in
 * one line naming the input and the heap's limit ({@link OutOfMemoryReport}), not as a stack trace.
 */
public final class PartitioningJob {
    /** The name the new partitioner is stored under in the ApplicationSpace. */
    public static final String PARTITIONER_NAME = "GraphPartitioner";

    private static final String USAGE = """
            usage: PartitioningModule [--output DIR] [--no-png] <ApplicationSpacesModule location> <ApplicationSpace ID>
              Partitions the ApplicationSpace with the GraphPartitioner (Part POST, spec 5.4) and writes
              SetPartitions.txt, TrajectoryClusters.txt, graph_before_sum_0.dot, graph.dot and dsg_<n>.dot
              into DIR (default: the current folder), PNGs where Graphviz is installed, and
              <location>_new with the old data and the new partitioner.""";

    /** What a run produced. */
    public record Result(GraphPartitioner partitioner, Path newLocation, List<Path> files) { }

    private PartitioningJob() {
    }

    public static void main(String[] args) {
        System.exit(run(args, System.out, System.err));
    }

    /** Runs the command; returns the exit status. */
    public static int run(String[] args, PrintStream out, PrintStream err) {
        Path output = Path.of("");
        boolean png = true;
        List<String> positional = new ArrayList<>();
        for (int i = 0; i < args.length; i++) {
            switch (args[i]) {
                case "-h", "--help" -> {
                    out.println(USAGE);
                    return 0;
                }
                case "-o", "--output" -> {
                    if (i + 1 >= args.length) {
                        err.println("PartitioningModule: " + args[i] + " needs a folder\n" + USAGE);
                        return 2;
                    }
                    output = Path.of(args[++i]);
                }
                case "--no-png" -> png = false;
                default -> {
                    if (args[i].startsWith("--") && positional.isEmpty()) {
                        err.println("PartitioningModule: unknown option " + args[i] + "\n" + USAGE);
                        return 2;
                    }
                    positional.add(args[i]);
                }
            }
        }
        if (positional.size() != 2) {
            err.println("PartitioningModule: expected 2 arguments, got " + positional.size() + "\n" + USAGE);
            return 2;
        }
        String[] stage = {"reading the ApplicationSpacesModule at " + positional.get(0)};
        try {
            Result r = partition(Path.of(positional.get(0)), positional.get(1), output, png, line -> {
                stage[0] = stageOf(line, positional.get(0), positional.get(1), stage[0]);
                err.println(line);
            });
            out.println("PartitioningModule: " + r.partitioner().getNumberOfPartitions() + " partitions of '"
                    + positional.get(1) + "'; " + r.files().size() + " files in "
                    + output.toAbsolutePath().normalize() + "; new module at " + r.newLocation());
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
     * Partitions the space {@code spaceID} of the module at {@code location}.
     *
     * @param output   the folder for the text and dot files
     * @param render   whether to render PNGs where Graphviz is installed
     * @param progress where progress lines go
     * @throws StorageException         if the module cannot be read (file and line named) or the new
     *                                  one cannot be written
     * @throws IllegalArgumentException if the module has no such space
     */
    public static Result partition(Path location, String spaceID, Path output, boolean render,
                                   java.util.function.Consumer<String> progress) throws IOException {
        Path loc = location.toAbsolutePath().normalize();
        if (!Files.isDirectory(loc)) {
            throw new StorageException(loc.toString(), -1, "no ApplicationSpacesModule folder at " + location);
        }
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
        GraphPartitioner p = new GraphPartitioner(Part.POST).onProgress(progress);
        long t1 = System.nanoTime();
        p.partition(space);
        progress.accept(String.format("partitioned in %.1f s: %d DSGs", (System.nanoTime() - t1) / 1e9,
                p.getNumberOfPartitions()));
        List<Path> files = new PartitioningOutputs(progress).write(output, space, p, render);
        space.addPartitioner(PARTITIONER_NAME, p);
        Path newLocation = loc.resolveSibling(loc.getFileName() + "_new");
        progress.accept("writing " + newLocation);
        ApplicationSpacesModuleWriterFactory.getWriter(MediaType.FILESYSTEM).write(module, newLocation.toString());
        return new Result(p, newLocation, files);
    }
}
