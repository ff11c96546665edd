package macs.ofai.learning.data;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.InvalidObjectException;
import java.io.ObjectInputStream;
import java.io.ObjectOutputStream;
import java.text.Normalizer;
import java.util.List;

import org.junit.jupiter.api.Test;

/**
 * Poison IDs are refused where they enter (issue 10: a TrajectorySet ID with U+0000 was accepted
 * and broke every later partitioning; one with a newline split a line of SetPartitions.txt; IDs
 * differing only in case or normalisation were distinct sets that look the same).
 */
class IdentifiersTest {

    private static final String NFC = "caf\u00e9";
    private static final String NFD = "cafe\u0301";

    @Test
    void controlLineBreakingAndBidiCharactersAreRefusedEverywhere() {
        for (String id : List.of("ts\u000099", "line\nbreak", "cr\r", "tab\tid", "esc\u001b[31m", "del\u007f",
                "c1\u0085", "ls\u2028", "ps\u2029", "rlo\u202Eevil", "isolate\u2066x", "lone\ud800")) {
            IdentifierException e = assertThrows(IdentifierException.class, () -> new TrajectorySet(id), id);
            assertTrue(e.getMessage().contains("U+"), e.getMessage());
            assertTrue(e.getMessage().indexOf('\n') < 0 && e.getMessage().indexOf(0) < 0, "the message is one clean line");
            assertThrows(IdentifierException.class, () -> new ApplicationSpace(id), id);
            assertThrows(IdentifierException.class, () -> new GenericTrajectory<>(id, Double.class), id);
            assertThrows(IdentifierException.class, () -> new ApplicationSpacesModule(id), id);
            assertThrows(IdentifierException.class, () -> new ApplicationSpace("s").addPartitioner(id, null), id);
        }
        assertThrows(IdentifierException.class, () -> new TrajectorySet(" \t "));
        assertThrows(IdentifierException.class, () -> new TrajectorySet("x".repeat(Identifiers.MAX_UTF8_BYTES + 1)));
        assertEquals("x".repeat(Identifiers.MAX_UTF8_BYTES), new TrajectorySet("x".repeat(Identifiers.MAX_UTF8_BYTES)).getID());
        // what stays allowed: spaces, punctuation, any script, emoji sequences with joiners
        for (String id : List.of("Action A", " spaced ", "a/b", "100% sure", "日本語", "👩\u200d🔬", "..")) {
            assertEquals(id, new TrajectorySet(id).getID());
        }
    }

    @Test
    void invisibleCharactersCannotMakeALookAlike() {
        // default-ignorable code points render as nothing: "\u200Bts01" would look like "ts01"
        for (String id : List.of("\u200Bts01", "ts01\uFEFF", "ts\u00AD01", "ts\u206001", "ts01\uDB40\uDC01",
                "ts\u180E01", "ts\u3164")) {
            IdentifierException e = assertThrows(IdentifierException.class, () -> new TrajectorySet(id), id);
            assertTrue(e.getMessage().contains("invisible"), e.getMessage());
            assertTrue(e.getMessage().contains("\\u"), "the message shows the character: " + e.getMessage());
        }
        // the joiners that scripts and emoji need stay allowed, but cannot sit beside their look-alike
        ApplicationSpace space = new ApplicationSpace("s");
        space.addTrajectorySet(new TrajectorySet("ts01"));
        IdentifierException twin = assertThrows(IdentifierException.class,
                () -> space.addTrajectorySet(new TrajectorySet("ts\u200D01")));
        assertTrue(twin.getMessage().contains("invisible joiner"), twin.getMessage());
        assertThrows(IdentifierException.class, () -> space.requireAddable(new TrajectorySet("ts\uFE0F01")));
        assertEquals(List.of("ts01"), List.copyOf(space.getTrajectorySetIDs()));
        ApplicationSpacesModule m = new ApplicationSpacesModule("m");
        m.getOrCreateApplicationSpace("push");
        assertThrows(IdentifierException.class, () -> m.requireAddable("pu\u200Csh", new TrajectorySet("a")));
        assertTrue(m.requireAddable("push", new TrajectorySet("a")));
        assertEquals(false, m.requireAddable("lift", new TrajectorySet("a")));
        assertEquals(List.of("push"), List.copyOf(m.getApplicationSpaceIDs()), "requireAddable changes nothing");
    }

    @Test
    void idsAreNormalisedToNfcSoTheTwoCafesAreOneSet() {
        assertNotEquals(NFC, NFD);
        TrajectorySet a = new TrajectorySet(NFD);
        assertEquals(NFC, a.getID());
        assertTrue(Normalizer.isNormalized(new GenericTrajectory<>(NFD, Double.class).getID(), Normalizer.Form.NFC));
        ApplicationSpace space = new ApplicationSpace("s");
        space.addTrajectorySet(new TrajectorySet(NFC));
        space.addTrajectorySet(a);
        assertEquals(1, space.size(), "the NFD set replaced the NFC one: they are one ID");
        ApplicationSpacesModule m = new ApplicationSpacesModule("m");
        assertEquals(NFC, m.getOrCreateApplicationSpace(NFD).getID());
        assertEquals(m.getOrCreateApplicationSpace(NFC), m.getOrCreateApplicationSpace(NFD));
        assertEquals(1, m.getApplicationSpaceIDs().size());
    }

    @Test
    void idsThatDifferOnlyInCaseCannotShareAContainer() {
        ApplicationSpace space = new ApplicationSpace("s");
        space.addTrajectorySet(new TrajectorySet("ts01"));
        IdentifierException e = assertThrows(IdentifierException.class, () -> space.addTrajectorySet(new TrajectorySet("TS01")));
        assertTrue(e.getMessage().contains("'TS01'") && e.getMessage().contains("'ts01'") && e.getMessage().contains("case"),
                e.getMessage());
        space.addTrajectorySet(new TrajectorySet("ts01")); // a replacement is fine
        assertThrows(IdentifierException.class, () -> space.addTrajectorySet(new TrajectorySet("Ts01")));
        space.removeTrajectorySet("ts01");
        space.addTrajectorySet(new TrajectorySet("TS01")); // once the other is gone, the name is free
        assertEquals(List.of("TS01"), List.copyOf(space.getTrajectorySetIDs()));

        TrajectorySet set = new TrajectorySet("set");
        set.add(GenericTrajectory.ofDoubles("Straße", new long[] {0}, new double[] {1}));
        assertThrows(IdentifierException.class, () -> set.add(GenericTrajectory.ofDoubles("STRASSE", new long[] {0}, new double[] {1})));
        ApplicationSpacesModule m = new ApplicationSpacesModule("m");
        m.getOrCreateApplicationSpace("lift");
        assertThrows(IdentifierException.class, () -> m.getOrCreateApplicationSpace("Lift"));
        assertThrows(IdentifierException.class, () -> m.addApplicationSpace(new ApplicationSpace("LIFT")));
    }

    @Test
    void aDeserialisedSetWithAPoisonIdIsRefused() throws Exception {
        TrajectorySet s = new TrajectorySet("tsX99");
        s.add(GenericTrajectory.ofDoubles("c", new long[] {0, 1}, new double[] {1, 2}));
        java.lang.reflect.Field id = TrajectorySet.class.getDeclaredField("id");
        id.setAccessible(true);
        for (String poison : List.of("ts\u000099", "a\nb", NFD)) {
            id.set(s, poison);
            InvalidObjectException e = assertThrows(InvalidObjectException.class, () -> roundTrip(s), poison);
            assertTrue(e.getMessage().contains("invalid ID"), e.getMessage());
        }
        GenericTrajectory<Double> t = GenericTrajectory.ofDoubles("c", new long[] {0, 1}, new double[] {1, 2});
        java.lang.reflect.Field tid = GenericTrajectory.class.getDeclaredField("id");
        tid.setAccessible(true);
        tid.set(t, "c\u0000");
        assertThrows(InvalidObjectException.class, () -> roundTrip(t));
    }

    static Object roundTrip(Object o) throws Exception {
        ByteArrayOutputStream b = new ByteArrayOutputStream();
        try (ObjectOutputStream out = new ObjectOutputStream(b)) {
            out.writeObject(o);
        }
        try (ObjectInputStream in = new ObjectInputStream(new ByteArrayInputStream(b.toByteArray()))) {
            return in.readObject();
        }
    }
}
