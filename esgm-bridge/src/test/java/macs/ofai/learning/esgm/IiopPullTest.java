package macs.ofai.learning.esgm;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;

import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.omg.CORBA.ORB;

import macs.ofai.esgm.PullResult;
import macs.ofai.esgm.StampedFrame;
import macs.ofai.esgm.StreamInfo;
import macs.ofai.esgm.UnknownStream;
import macs.ofai.learning.esgm.simulator.EsgmSimulator;
import macs.ofai.learning.esgm.simulator.LiftingSession;
import macs.ofai.learning.esgm.simulator.SimulationScript;

/**
 * The IDL over real IIOP on loopback: the simulator's ORB and the client's ORB are separate, and
 * every frame (EntityFrames built of the forward-declared AttributeValuePair) arrives as served.
 */
class IiopPullTest {

    private SimulationScript script;
    private EsgmSimulator sim;
    private ORB orb;

    @BeforeEach
    void start() {
        script = new LiftingSession().seed(3).script(true, false);
        sim = EsgmSimulator.start(script, "127.0.0.1", 0, () -> Long.MAX_VALUE, 0, null, null);
        orb = EsgmOrbs.newClientOrb(2000, 2000);
    }

    @AfterEach
    void stop() {
        orb.shutdown(false);
        orb.destroy();
        sim.close();
    }

    static void assertSameFrame(SimulationScript.Frame expected, StampedFrame actual) {
        assertEquals(expected.stamp(), actual.stamp);
        assertEquals(expected.frame().name, actual.frame.name);
        assertEquals(expected.frame().attributes.length, actual.frame.attributes.length);
        for (int i = 0; i < expected.frame().attributes.length; i++) {
            var e = expected.frame().attributes[i];
            var a = actual.frame.attributes[i];
            assertEquals(e.attribute, a.attribute);
            assertEquals(e.value.discriminator().value(), a.value.discriminator().value());
            switch (e.value.discriminator().value()) {
                case macs.ofai.esgm.ValueKind._VK_DOUBLE ->
                    assertEquals(Double.doubleToLongBits(e.value.double_value()), Double.doubleToLongBits(a.value.double_value()));
                case macs.ofai.esgm.ValueKind._VK_BOOLEAN -> assertEquals(e.value.bool_value(), a.value.bool_value());
                case macs.ofai.esgm.ValueKind._VK_LONG -> assertEquals(e.value.long_value(), a.value.long_value());
                case macs.ofai.esgm.ValueKind._VK_LONGLONG -> assertEquals(e.value.longlong_value(), a.value.longlong_value());
                default -> assertEquals(e.value.string_value(), a.value.string_value());
            }
        }
    }

    @Test
    void listsAndPullsEveryStreamAsServed() throws Exception {
        EsgmConnection c = EsgmConnection.atUrl(orb, sim.corbaloc());
        StreamInfo[] streams = c.listStreams();
        assertEquals(script.streams().size(), streams.length);
        for (int i = 0; i < streams.length; i++) {
            SimulationScript.Stream s = script.streams().get(i);
            assertEquals(s.name(), streams[i].name);
            assertEquals(s.entity(), streams[i].entity);
            assertEquals(s.frames().size(), streams[i].next);
            // Pull in chunks of 7 to check that positions continue across pulls.
            List<StampedFrame> got = new ArrayList<>();
            long from = 0;
            while (true) {
                PullResult r = c.pull(s.name(), from, 7);
                assertEquals(0, r.first_held);
                if (r.frames.length == 0) {
                    assertEquals(from, r.next);
                    break;
                }
                assertTrue(r.frames.length <= 7);
                got.addAll(List.of(r.frames));
                from = r.next;
            }
            assertEquals(s.frames().size(), got.size());
            for (int k = 0; k < got.size(); k++) {
                assertEquals(k, got.get(k).position);
                assertSameFrame(s.frames().get(k), got.get(k));
            }
        }
        assertEquals(Long.MAX_VALUE, c.currentTime());
    }

    @Test
    void unknownStreamIsAnExceptionNamingIt() throws Exception {
        EsgmConnection c = EsgmConnection.atUrl(orb, sim.corbaloc());
        UnknownStream e = assertThrows(UnknownStream.class, () -> c.pull("sonar 9", 0, 10));
        assertEquals("sonar 9", e.name);
    }

    @Test
    void historyLimitsWhatIsHeld() throws Exception {
        try (EsgmSimulator small = EsgmSimulator.start(script, "127.0.0.1", 0, () -> Long.MAX_VALUE, 5, null, null)) {
            EsgmConnection c = EsgmConnection.atUrl(orb, small.corbaloc());
            int n = script.stream("contact").frames().size();
            PullResult r = c.pull("contact", 0, 100);
            assertEquals(n - 5, r.first_held);
            assertEquals(5, r.frames.length);
            assertEquals(n - 5, r.frames[0].position);
        }
    }

    @Test
    void realTimePlaybackReleasesFramesByTheirStamps() throws Exception {
        long first = script.firstStamp();
        long[] now = {first - 1};
        try (EsgmSimulator timed = EsgmSimulator.start(script, "127.0.0.1", 0, () -> now[0], 0, null, null)) {
            EsgmConnection c = EsgmConnection.atUrl(orb, timed.corbaloc());
            assertEquals(0, c.pull("contact", 0, 0).frames.length);
            now[0] = first + 45; // frames at +0, +20, +40
            PullResult r = c.pull("contact", 0, 0);
            assertArrayEquals(new long[] {first, first + 20, first + 40},
                    java.util.Arrays.stream(r.frames).mapToLong(f -> f.stamp).toArray());
            assertEquals(3, r.next);
        }
    }

    @Test
    void aGoneServerIsAnUnavailableExceptionNamingTheUrl() {
        String url = sim.corbaloc();
        sim.close();
        EsgmConnection c = EsgmConnection.atUrl(orb, url);
        EsgmUnavailableException e = assertThrows(EsgmUnavailableException.class, () -> c.pull("contact", 0, 1));
        assertTrue(e.getMessage().contains(url) && e.getMessage().contains("'contact'"), e.getMessage());
        sim = EsgmSimulator.start(script, "127.0.0.1", 0, () -> Long.MAX_VALUE, 0, null, null); // for stop()
    }
}
