package macs.ofai.learning.io.trajectory;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;

import com.code_intelligence.jazzer.junit.FuzzTest;

import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.Identifiers;
import macs.ofai.learning.io.StorageException;

/**
 * Fuzzes the {@code trajectory.xml} reader: any bytes either read as a trajectory that obeys the
 * data rules and writes back to an equal one, or are refused with a {@link StorageException}. In a
 * normal test run the inputs in {@code TrajectoryXmlFuzzTestInputs/readsOrRefuses} are replayed;
 * {@code bin/fuzz TrajectoryXmlFuzzTest#readsOrRefuses 10m} fuzzes.
 */
class TrajectoryXmlFuzzTest {
    private static final GenericTrajectoryXMLFileReader READER = new GenericTrajectoryXMLFileReader();
    private static final GenericTrajectoryXMLFileWriter WRITER = new GenericTrajectoryXMLFileWriter();

    @FuzzTest(maxDuration = "10m")
    void readsOrRefuses(byte[] input) throws Exception {
        GenericTrajectory<?> t;
        try {
            t = READER.read(new ByteArrayInputStream(input), "fuzz.xml");
        } catch (StorageException e) {
            assertTrue(e.getMessage().startsWith("fuzz.xml"), e.getMessage());
            return;
        }
        assertTrue(Identifiers.isValid(t.getID()), t.getID());
        assertTrue(t.size() <= GenericTrajectory.MAX_SAMPLES);
        for (int i = 1; i < t.size(); i++) {
            assertTrue(t.getTime(i) > t.getTime(i - 1));
        }
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        WRITER.write(t, out, "back.xml");
        assertEquals(t, READER.read(new ByteArrayInputStream(out.toByteArray()), "back.xml"));
    }

    /**
     * The one-pass reading of canonical files ({@link CanonicalTrajectoryFile}) never reads what the
     * full reader refuses, and where it answers, it answers the same trajectory.
     * {@code bin/fuzz TrajectoryXmlFuzzTest#fastPassAgreesWithFullReader 10m} fuzzes.
     */
    @FuzzTest(maxDuration = "10m")
    void fastPassAgreesWithFullReader(byte[] input) {
        GenericTrajectory<?> fast = CanonicalTrajectoryFile.parse(input, input.length,
                macs.ofai.learning.data.types.DataTypeRegistry.getDefault());
        if (fast == null) {
            return;
        }
        GenericTrajectory<?> full;
        try {
            full = READER.readStreaming(new ByteArrayInputStream(input), "fuzz.xml");
        } catch (StorageException e) {
            throw new AssertionError("read in one pass, refused by the full reader: " + e.getMessage(), e);
        }
        assertEquals(full, fast);
    }
}
