package macs.ofai.learning.characterisation;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.Set;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.Part;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.data.types.Action;
import macs.ofai.learning.data.types.ColorBlob;
import macs.ofai.learning.io.MediaType;
import macs.ofai.learning.io.StorageException;
import macs.ofai.learning.io.eventCharacteriser.EventCharacteriserReaderFactory;
import macs.ofai.learning.io.eventCharacteriser.EventCharacteriserWriterFactory;
import macs.ofai.learning.io.eventCharacteriser.NeuralNetworkEventCharacteriserWriter;
import macs.ofai.learning.io.eventCharacteriser.PrototypeEventCharacteriserWriter;

/** Both characterisers through the writers and readers the factories find (spec 2.3). */
class EventCharacteriserStorageTest {
    @TempDir
    Path dir;

    private EventCharacteriser roundTrip(EventCharacteriser c, ApplicationSpace space) throws IOException {
        Path file = dir.resolve("eventCharacterisers").resolve("EventCharacteriserModule.xml");
        Files.createDirectories(file.getParent());
        EventCharacteriserWriterFactory.write(c, file);
        String xml = Files.readString(file, StandardCharsets.UTF_8);
        assertTrue(xml.contains("<EventCharacteriser class=\"" + c.getClass().getName() + "\">"), xml);
        return EventCharacteriserReaderFactory.read(file, space);
    }

    /** A space with a composite numeric channel (ColorBlob) and an Action channel besides X and Mode. */
    private static ApplicationSpace richSpace() {
        ApplicationSpace space = PrototypeEventCharacteriserTest.handBuilt();
        int k = 0;
        for (TrajectorySet s : space.getTrajectorySets()) {
            GenericTrajectory<ColorBlob> blob = new GenericTrajectory<>("Blob", ColorBlob.class);
            GenericTrajectory<Action> action = new GenericTrajectory<>("Behaviour state", Action.class);
            for (long t = 0; t <= 40; t += 10) {
                blob.add(t, new ColorBlob(t + k, 2 * t, 10 + k, 255, k * 20, 0));
                action.add(t, new Action(t < 20 ? "idle" : "pick up"));
            }
            s.add(blob);
            s.add(action);
            k++;
        }
        return space;
    }

    @Test
    void prototypesRoundTrip() throws IOException {
        ApplicationSpace space = richSpace();
        LabelPartitioner p = PrototypeEventCharacteriserTest.handPartitioner(space);
        PrototypeEventCharacteriser c = new PrototypeEventCharacteriser(5);
        c.characterise(space, p, new FixedChannelExtractor(macs.ofai.learning.channelExtraction.ChannelExtractor.Type.OUTCOME,
                3, Map.of(0, Set.of("X", "Mode", "Blob", "Behaviour state"), 1, Set.of("X", "Mode"))));
        assertTrue(c.prototype(0, "Blob", Part.POST).orElseThrow() instanceof NumericPrototype n && n.components().size() == 6);
        assertInstanceOf(PrototypeEventCharacteriserWriter.class, EventCharacteriserWriterFactory.getWriter(c, MediaType.FILESYSTEM));
        EventCharacteriser back = roundTrip(c, space);
        assertEquals(c, back);
        assertEquals(c.getNotes(), back.getNotes());
        assertFalse(c.getNotes().isEmpty());
        // an uncharacterised one too
        assertEquals(new PrototypeEventCharacteriser(7), roundTrip(new PrototypeEventCharacteriser(7), space));
    }

    @Test
    void neuralNetworkRoundTripsAndPredictsTheSame() throws IOException {
        ApplicationSpace space = SyntheticBehaviour.generate(42, 80, true);
        LabelPartitioner p = NeuralNetworkEventCharacteriserTest.labels(space);
        space.addPartitioner("PartitioningModule", p);
        NeuralNetworkEventCharacteriser c = new NeuralNetworkEventCharacteriser(
                NeuralNetworkSettings.DEFAULT.withCueChannels(List.of("Cue", "Distractor")));
        c.characterise(space, p, null);
        assertInstanceOf(NeuralNetworkEventCharacteriserWriter.class,
                EventCharacteriserWriterFactory.getWriter(c, MediaType.FILESYSTEM));
        NeuralNetworkEventCharacteriser back = (NeuralNetworkEventCharacteriser) roundTrip(c, space);
        assertEquals(c, back);
        assertEquals("PartitioningModule", back.getProvenance().partitionerName());
        for (TrajectorySet s : space.getTrajectorySets()) {
            assertEquals(c.predict(s), back.predict(s), s.getID());
        }
        NeuralNetworkEventCharacteriser untrained = new NeuralNetworkEventCharacteriser();
        assertEquals(untrained, roundTrip(untrained, space));
    }

    /** Writes {@code c}, applies {@code edit} to the text, reads it back: the error must name file and line. */
    private StorageException corrupted(EventCharacteriser c, ApplicationSpace space, String from, String to)
            throws IOException {
        Path file = dir.resolve("bad.xml");
        EventCharacteriserWriterFactory.write(c, file);
        String xml = Files.readString(file, StandardCharsets.UTF_8);
        assertTrue(xml.contains(from), "the stored form holds " + from);
        Files.writeString(file, xml.replaceFirst(java.util.regex.Pattern.quote(from),
                java.util.regex.Matcher.quoteReplacement(to)), StandardCharsets.UTF_8);
        StorageException e = assertThrows(StorageException.class, () -> EventCharacteriserReaderFactory.read(file, space));
        assertTrue(e.getMessage().startsWith(file.toString() + ":"), e.getMessage());
        assertTrue(e.getLine() > 0, e.getMessage());
        return e;
    }

    @Test
    void corruptStoredPrototypesAreRefusedNamingFileAndLine() throws IOException {
        ApplicationSpace space = PrototypeEventCharacteriserTest.handBuilt();
        LabelPartitioner p = PrototypeEventCharacteriserTest.handPartitioner(space);
        PrototypeEventCharacteriser c = new PrototypeEventCharacteriser(3);
        c.characterise(space, p, null);
        assertTrue(corrupted(c, space, "<Mean>1.0 2.5 4.0</Mean>", "<Mean>1.0 oops 4.0</Mean>").getMessage()
                .contains("not a number"));
        assertTrue(corrupted(c, space, "<Mean>1.0 2.5 4.0</Mean>", "<Mean>1.0 2.5</Mean>").getMessage()
                .contains("2 numbers, expected 3"));
        assertTrue(corrupted(c, space, "<Spread>1.0 1.5 2.0</Spread>", "<Spread>1.0 -1.5 2.0</Spread>").getMessage()
                .contains("spread -1.5"));
        assertTrue(corrupted(c, space, "type=\"java.lang.Double\"", "type=\"java.lang.Runtime\"").getMessage()
                .contains("'java.lang.Runtime' is not registered"));
        assertTrue(corrupted(c, space, "<Frequency>0.5</Frequency>", "<Frequency>1.5</Frequency>").getMessage()
                .contains("outside (0, 1]"));
        assertTrue(corrupted(c, space, "<Mean>1.0 2.5 4.0</Mean>", "<Mean>1.0 NaN 4.0</Mean>").getMessage()
                .contains("NaN"));
        assertTrue(corrupted(c, space, "<Mode>5</Mode>", "<Mode>five</Mode>").getMessage()
                .contains("not a macs.ofai.learning.data.types.Index"));
    }

    @Test
    void corruptStoredNetworksAreRefusedNamingFileAndLine() throws IOException {
        ApplicationSpace space = SyntheticBehaviour.generate(42, 40, true);
        NeuralNetworkEventCharacteriser c = new NeuralNetworkEventCharacteriser(
                NeuralNetworkSettings.DEFAULT.withCueChannels(List.of("Cue")));
        c.characterise(space, NeuralNetworkEventCharacteriserTest.labels(space), null);
        assertTrue(corrupted(c, space, "<HiddenUnits>8</HiddenUnits>", "<HiddenUnits>0</HiddenUnits>").getMessage()
                .contains("parameter HiddenUnits"));
        assertTrue(corrupted(c, space, "inputs=\"16\"", "inputs=\"15\"").getMessage().contains("parameters"));
        assertTrue(corrupted(c, space, "<Resolution>16</Resolution>", "<Resolution>8</Resolution>").getMessage()
                .contains("16 inputs"));
        assertTrue(corrupted(c, space, "type=\"java.lang.Double\"", "type=\"macs.ofai.learning.data.types.Index\"")
                .getMessage().contains("categorical"));
    }
}
