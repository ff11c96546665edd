package macs.ofai.robot.kurt2.world;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The world file and the geometry under the simulator: hand-computed rays and overlaps. */
class WorldTest {

    @Test
    void raysMeetTheNearestSurface() {
        World w = World.parse("""
                room -2.5 -2.5 2.5 2.5
                box b1 light 1.0 0 0.2 0.2
                obstacle pillar -1 1 0.4 0.4 45
                """, "test");
        // Along +x from the origin: the box's near face at x = 0.9.
        assertEquals(0.9, w.raycast(0, 0, 0), 1e-12);
        // Along +y: the north wall's inner face at y = 2.5.
        assertEquals(2.5, w.raycast(0, 0, Math.PI / 2), 1e-12);
        // From (0, 0.5) along +x the box (|y| <= 0.1) is missed: the east wall at 2.5.
        assertEquals(2.5, w.raycast(0, 0.5, 0), 1e-12);
        // 30 degrees up from (2.22, 0.13): the east wall after 0.28 / cos 30°.
        assertEquals(0.28 / Math.cos(Math.toRadians(30)), w.raycast(2.22, 0.13, Math.toRadians(30)), 1e-12);
        // The pillar, a 0.4 m square turned 45° at (-1, 1), shows the origin a face: sqrt(2) - 0.2.
        assertEquals(Math.sqrt(2) - 0.2, w.raycast(0, 0, Math.toRadians(135)), 1e-12);
        // A ray starting inside a box meets it at once.
        assertEquals(0, w.raycast(1.0, 0, 1.0), 0);
    }

    @Test
    void overlapIsAreaNotTouching() {
        Polygon a = Polygon.box(0, 0, 1, 1);
        assertTrue(a.overlaps(Polygon.box(0.5, 0.5, 1.5, 1.5)));
        assertFalse(a.overlaps(Polygon.box(1, 0, 2, 1)), "sharing an edge is touching");
        assertFalse(a.overlaps(Polygon.box(1.001, 0, 2, 1)));
        // A diamond whose corner reaches just into the square.
        Polygon diamond = Polygon.rectangle(1.5, 0.5, Math.sqrt(2) * 0.5, Math.sqrt(2) * 0.5, Math.PI / 4);
        assertFalse(a.overlaps(diamond), "the corner of the diamond is at x = 1.0");
        assertTrue(a.overlaps(diamond.translated(-0.01, 0)));
    }

    @Test
    void fileItemsAndStart(@TempDir Path dir) throws Exception {
        Path f = dir.resolve("lab.world");
        Files.writeString(f, """
                # a lab
                room 0 0 6 5
                wall 3 0 3 2          # a partition
                box crate heavy 4.5 3.5 0.6 0.6 90
                box carton light 1.5 3.5 0.2 0.3 0 0.8
                start 1 1 90
                experimenter 0.3
                """);
        World w = World.read(f);
        assertEquals(5, w.fixed().size(), "four room walls and the partition");
        assertEquals(2, w.boxes().size());
        assertTrue(w.box("crate").heavy());
        assertEquals(0.8, w.box("carton").mass(), 0);
        assertEquals(World.DEFAULT_LIGHT_MASS, World.parse("box c light 0 0 1 1", "x").box("c").mass(), 0);
        assertEquals(1, w.startX(), 0);
        assertEquals(Math.PI / 2, w.startHeading(), 1e-12);
        assertEquals(0.3, w.experimenterDistance(), 0);
        // The partition (0.1 thick, centred on x = 3) from (1, 1) eastwards: its west face at 2.95.
        assertEquals(1.95, w.raycast(1, 1, 0), 1e-12);
        // The crate turned 90°: 0.6 × 0.6 either way, its west face at 4.2.
        assertEquals(4.2 - 1.5, w.raycast(1.5, 3.5 - 0.2, 0), 1e-12);
    }

    @Test
    void badLinesAreNamedWithFileAndLine() {
        assertEquals("w.world:2: unknown item 'tree' (room, wall, obstacle, column, box, drum, start, experimenter)",
                assertThrows(WorldFileException.class, () -> World.parse("room 0 0 5 5\ntree 1 1", "w.world")).getMessage());
        assertEquals("w.world:1: value 3 of 'box' is not a number: 'x'", assertThrows(WorldFileException.class,
                () -> World.parse("box b light x 1 1 1 0", "w.world")).getMessage());
        assertEquals("w.world:1: box 'b' is 'medium', not light or heavy", assertThrows(WorldFileException.class,
                () -> World.parse("box b medium 1 1 1 1 0", "w.world")).getMessage());
        assertEquals("w.world:1: the width of 'obstacle' must be > 0, not -1", assertThrows(WorldFileException.class,
                () -> World.parse("obstacle o 1 1 -1 1", "w.world")).getMessage());
        assertEquals("w.world:3: a second item named 'b'", assertThrows(WorldFileException.class,
                () -> World.parse("box b light 1 1 0.2 0.2\n\nbox b light 3 3 0.2 0.2", "w.world")).getMessage());
        assertEquals("w.world:2: box 'b' overlaps wall west", assertThrows(WorldFileException.class,
                () -> World.parse("room 0 0 5 5\nbox b light 0.05 1 0.2 0.2", "w.world")).getMessage());
        assertEquals("w.world:1: 'start' takes 3 values, not 2: start 1 2", assertThrows(WorldFileException.class,
                () -> World.parse("start 1 2", "w.world")).getMessage());
        WorldFileException missing = assertThrows(WorldFileException.class, () -> World.read(Path.of("/nonexistent/x.world")));
        assertTrue(missing.getMessage().startsWith("/nonexistent/x.world: cannot be read"), missing.getMessage());
    }
}
