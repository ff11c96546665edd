package macs.ofai.learning.io.trajectory;

import java.io.IOException;
import java.io.OutputStream;
import java.io.OutputStreamWriter;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Objects;
import java.util.Set;

import macs.ofai.learning.data.internal.TrajectoryArrays;
import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.types.DataType;
import macs.ofai.learning.data.types.DataTypeRegistry;
import macs.ofai.learning.io.internal.AtomicFiles;
import macs.ofai.learning.io.MediaType;
import macs.ofai.learning.io.StorageException;
import macs.ofai.learning.io.xml.XmlOutput;

/**
 * Writes a GenericTrajectory as {@code trajectory.xml} (spec 2.3, annex A.1):
 * <pre>{@code
 * <?xml version="1.0" encoding="UTF-8"?>
 * <!DOCTYPE GenericTrajectory SYSTEM "GenericTrajectory.dtd">
 * <GenericTrajectory>
 *   <Id>Channel A</Id>
 *   <Type>java.lang.Double</Type>
 *   <BeginOfActionApplication>1000</BeginOfActionApplication>
 *   <EndOfActionApplication>2000</EndOfActionApplication>
 *   <DataSets>
 *     <Datum><Time>900</Time><Data>0.25</Data></Datum>
 *   </DataSets>
 * </GenericTrajectory>
 * }</pre>
 * {@code Type} is the canonical name under which the data type is registered in the
 * {@link DataTypeRegistry}; {@code Time} the stamp in milliseconds; {@code Data} the value's
 * {@code toString()}, escaped (text is kept exactly, white space included); begin and end the
 * trajectory's effective begin and end of application. The DOCTYPE names the DTD by its file name,
 * so {@code xmllint --valid --path <dtd folder>} checks a file against it.
 *
 * <p>Before anything is written, every datum of a type other than the JDK's own is checked to read
 * back equal from its string form (spec 2.2.1's requirement), and an unregistered type is refused:
 * a trajectory that could not be read back is never stored. Files are replaced atomically
 * ({@link AtomicFiles}). Values are formatted into a reused buffer, without per-datum allocation
 * for {@code Double} data.
 *
 * <p>Thread-safe.
 */
public final class GenericTrajectoryXMLFileWriter implements TrajectoryWriter {
    /** The file name of a stored trajectory inside its folder. */
    public static final String FILE_NAME = "trajectory.xml";
    /** The system ID written into the DOCTYPE: the DTD's file name. */
    public static final String DTD_SYSTEM_ID = "GenericTrajectory.dtd";
    /** The root element. */
    public static final String ROOT = "GenericTrajectory";

    /** Types whose toString() provably reads back equal through the registry's parser. */
    private static final Set<Class<?>> SELF_EVIDENT = Set.of(Double.class, Float.class, Integer.class,
            Long.class, Boolean.class, String.class);
    private static final int CHUNK = 1 << 14;

    private final DataTypeRegistry registry;

    /** A writer resolving types through {@link DataTypeRegistry#getDefault()}. */
    public GenericTrajectoryXMLFileWriter() {
        this(DataTypeRegistry.getDefault());
    }

    /** A writer resolving types through {@code registry}. */
    public GenericTrajectoryXMLFileWriter(DataTypeRegistry registry) {
        this.registry = Objects.requireNonNull(registry, "registry");
    }

    @Override
    public String getMediaType() {
        return MediaType.FILESYSTEM;
    }

    /**
     * Writes {@code trajectory} to {@code <location>/trajectory.xml}, creating the folder where
     * missing and replacing the file atomically.
     */
    @Override
    public void write(GenericTrajectory<?> trajectory, String location) throws IOException {
        Path folder = Path.of(location);
        try {
            Files.createDirectories(folder);
        } catch (IOException e) {
            throw new StorageException(folder, "cannot create folder: " + e, e);
        }
        writeFile(trajectory, folder.resolve(FILE_NAME));
    }

    /**
     * Replaces {@code file} atomically by the XML of {@code trajectory} (content forced to the
     * device before the rename).
     *
     * @throws StorageException naming the file where the trajectory cannot be stored
     */
    public void writeFile(GenericTrajectory<?> trajectory, Path file) throws IOException {
        check(trajectory, file.toString());
        AtomicFiles.write(file, out -> write(trajectory, out, file.toString()));
    }

    /**
     * Checks that {@code trajectory} can be stored and read back: registered type, every datum's
     * string form parsing back equal, nothing XML cannot hold.
     *
     * @throws StorageException naming {@code fileName}, the sample and the value otherwise
     */
    public void check(GenericTrajectory<?> trajectory, String fileName) throws StorageException {
        DataType<?> type = typeOf(trajectory, fileName);
        if (trajectory.isNumeric() || SELF_EVIDENT.contains(trajectory.getType())) {
            return;
        }
        for (int i = 0; i < trajectory.size(); i++) {
            Object v = trajectory.getData(i);
            String s = v.toString();
            Object back;
            try {
                back = type.parse(s);
            } catch (RuntimeException e) {
                throw new StorageException(fileName, -1, "trajectory '" + trajectory.getID() + "', sample " + i
                        + " (time " + trajectory.getTime(i) + "): the string form '" + s + "' of the "
                        + type.name() + " does not read back: " + e.getMessage(), e);
            }
            if (!v.equals(back)) {
                throw new StorageException(fileName, -1, "trajectory '" + trajectory.getID() + "', sample " + i
                        + " (time " + trajectory.getTime(i) + "): the string form '" + s + "' of the "
                        + type.name() + " reads back as '" + back + "', a different value");
            }
        }
    }

    private DataType<?> typeOf(GenericTrajectory<?> trajectory, String fileName) throws StorageException {
        return registry.forClass(trajectory.getType()).orElseThrow(() -> new StorageException(fileName, -1,
                "trajectory '" + trajectory.getID() + "': data type " + trajectory.getType().getName()
                        + " is not registered in the DataTypeRegistry (registered: " + registry.names() + ")"));
    }

    /**
     * Writes the XML of {@code trajectory} to {@code out} (buffered here, flushed, not closed);
     * {@code fileName} is used in errors. Does not run {@link #check}.
     *
     * @throws StorageException where a string cannot be held by XML 1.0, or the type is unregistered
     */
    public void write(GenericTrajectory<?> trajectory, OutputStream out, String fileName) throws IOException {
        DataType<?> type = typeOf(trajectory, fileName);
        Writer w = new OutputStreamWriter(out, StandardCharsets.UTF_8);
        // buffers sized to the trajectory: a small one (a sensor's few hundred samples) is written
        // often, one set at a time, and should not cost a 100 KB of buffers each time
        int room = (int) Math.min(CHUNK, 512L + 64L * trajectory.size());
        StringBuilder sb = new StringBuilder(room + 256);
        char[] chunk = new char[room + 4096];
        sb.append("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n")
                .append("<!DOCTYPE ").append(ROOT).append(" SYSTEM \"").append(DTD_SYSTEM_ID).append("\">\n")
                .append('<').append(ROOT).append(">\n  <Id>");
        text(sb, trajectory.getID(), fileName, "Id", -1);
        sb.append("</Id>\n  <Type>").append(type.name()).append("</Type>\n  <BeginOfActionApplication>")
                .append(trajectory.getBeginOfApplication()).append("</BeginOfActionApplication>\n")
                .append("  <EndOfActionApplication>").append(trajectory.getEndOfApplication())
                .append("</EndOfActionApplication>\n  <DataSets>\n");
        int n = trajectory.size();
        long[] times = TrajectoryArrays.times(trajectory);
        if (trajectory.isNumeric()) {
            double[] values = TrajectoryArrays.doubles(trajectory);
            for (int i = 0; i < n; i++) {
                sb.append("    <Datum><Time>").append(times[i]).append("</Time><Data>")
                        .append(values[i]).append("</Data></Datum>\n");
                if (sb.length() >= room) {
                    drain(sb, chunk, w);
                }
            }
        } else {
            for (int i = 0; i < n; i++) {
                sb.append("    <Datum><Time>").append(times[i]).append("</Time><Data>");
                text(sb, trajectory.getData(i).toString(), fileName, "Data", i);
                sb.append("</Data></Datum>\n");
                if (sb.length() >= room) {
                    drain(sb, chunk, w);
                }
            }
        }
        sb.append("  </DataSets>\n</").append(ROOT).append(">\n");
        drain(sb, chunk, w);
        w.flush();
    }

    private static void text(StringBuilder sb, String s, String fileName, String element, int sample)
            throws StorageException {
        int at = sb.length();
        int bad = XmlOutput.escape(s, false, sb);
        if (bad >= 0) {
            sb.setLength(at);
            throw new StorageException(fileName, -1, "<" + element + ">" + (sample >= 0 ? " of sample " + sample : "")
                    + ": character U+" + String.format("%04X", (int) s.charAt(bad)) + " at position " + bad
                    + " cannot be stored in XML 1.0");
        }
    }

    private static void drain(StringBuilder sb, char[] chunk, Writer w) throws IOException {
        int len = sb.length();
        if (len <= chunk.length) {
            sb.getChars(0, len, chunk, 0);
            w.write(chunk, 0, len);
        } else {
            w.write(sb.toString());
        }
        sb.setLength(0);
    }
}
