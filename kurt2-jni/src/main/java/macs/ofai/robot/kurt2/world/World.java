package macs.ofai.robot.kurt2.world;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Locale;
import java.util.Set;

/**
 * A flat 2D world for the Kurt2 simulator: walls and fixed obstacles that nothing moves, heavy
 * boxes the base cannot move, light boxes it pushes along, the robot's start pose, and an optional
 * experimenter who puts displaced light boxes back on their marks.
 *
 * <p>The world file is text, one item a line, {@code #} starts a comment; lengths in metres,
 * headings in degrees counter-clockwise from the x axis (x east, y north):
 * <pre>
 * room X0 Y0 X1 Y1                       the four walls around that rectangle (their inner faces on it)
 * wall X0 Y0 X1 Y1                       a wall along the segment, 0.1 m thick, centred on it
 * obstacle NAME X Y WIDTH DEPTH [HEADING] a fixed obstacle: a WIDTH × DEPTH rectangle centred on X Y
 * column NAME X Y DIAMETER               a fixed round obstacle
 * box NAME light|heavy X Y WIDTH DEPTH [HEADING [MASS]]
 *                                        a box on its mark X Y; light ones (MASS kg, default 1.5)
 *                                        move when pushed, heavy ones do not
 * drum NAME light|heavy X Y DIAMETER [MASS]
 *                                        a round one
 * start X Y HEADING                      the robot's pose at the start (default 0 0 0)
 * experimenter DISTANCE                  a light box more than DISTANCE m from its mark is put back
 *                                        on it once the robot is at least 1.5 m from box and mark
 * </pre>
 * Any item but start and experimenter may end in {@code colour RRGGBB} (hexadecimal red, green,
 * blue), what the camera sees of it ({@link Kurt2Camera}); unsaid, walls, obstacles and columns are
 * grey ({@value #FIXED_COLOUR_HEX}), heavy boxes and drums dark red ({@value #HEAVY_COLOUR_HEX}),
 * light ones carton brown ({@value #LIGHT_COLOUR_HEX}).
 * DEPTH lies along the item's heading, WIDTH across it. Names are unique. Any other line, a
 * missing or malformed number, a side that is not positive, a repeated name, or a box whose mark
 * overlaps a wall, obstacle or other box is a {@link WorldFileException} naming the file and line.
 *
 * <p>The static part never changes; the boxes' positions do (a world is the state of one
 * simulation: {@link #copy()} gives a fresh one). Not thread-safe: the simulator guards it.
 */
public final class World {
    /** Thickness of walls, metres. */
    public static final double WALL_THICKNESS = 0.1;
    /** Light boxes weigh this much unless the file says otherwise, kg. */
    public static final double DEFAULT_LIGHT_MASS = 1.5;
    /** The experimenter keeps this far from the robot when putting a box back, metres. */
    public static final double EXPERIMENTER_CLEARANCE = 1.5;

    /** The colour of walls, obstacles and columns unless the file says otherwise (grey). */
    public static final String FIXED_COLOUR_HEX = "9a9a9a";
    /** The colour of heavy boxes and drums unless the file says otherwise (dark red). */
    public static final String HEAVY_COLOUR_HEX = "7a1f1f";
    /** The colour of light boxes and drums unless the file says otherwise (carton brown). */
    public static final String LIGHT_COLOUR_HEX = "c48a45";

    /** Something that does not move: a wall or a fixed obstacle; {@code colour} is 0xRRGGBB. */
    public record Fixed(String name, Polygon shape, int colour) {
    }

    /** What a ray hits first: how far, and the item (a {@link Fixed} or a {@link Box}). */
    public record Hit(double distance, Object item, int colour) {
    }

    /** A box: {@code heavy} ones are never moved by the base. */
    public static final class Box {
        private final String name;
        private final boolean heavy;
        private final boolean round;
        private final double width;
        private final double depth;
        private final double heading;
        private final double mass;
        private final double markX;
        private final double markY;
        private final int colour;
        private double x;
        private double y;
        private Polygon shape;

        Box(String name, boolean heavy, boolean round, double x, double y, double width, double depth, double heading,
                double mass, int colour) {
            this.name = name;
            this.colour = colour;
            this.heavy = heavy;
            this.round = round;
            this.width = width;
            this.depth = depth;
            this.heading = heading;
            this.mass = mass;
            this.markX = x;
            this.markY = y;
            moveTo(x, y);
        }

        Box(Box b) {
            this(b.name, b.heavy, b.round, b.markX, b.markY, b.width, b.depth, b.heading, b.mass, b.colour);
            moveTo(b.x, b.y);
        }

        void moveTo(double nx, double ny) {
            x = nx;
            y = ny;
            shape = shapeAt(nx, ny);
        }

        /** The footprint if the box stood at (nx, ny). */
        Polygon shapeAt(double nx, double ny) {
            return round ? Polygon.circle(nx, ny, width) : Polygon.rectangle(nx, ny, width, depth, heading);
        }

        /** Whether it is a drum (round) rather than a box. */
        public boolean round() {
            return round;
        }

        public String name() {
            return name;
        }

        public boolean heavy() {
            return heavy;
        }

        /** What the camera sees of it, 0xRRGGBB. */
        public int colour() {
            return colour;
        }

        /** kg (light boxes; for a heavy one, what the file said). */
        public double mass() {
            return mass;
        }

        public double x() {
            return x;
        }

        public double y() {
            return y;
        }

        public double markX() {
            return markX;
        }

        public double markY() {
            return markY;
        }

        /** How far the box stands from its mark. */
        public double displacement() {
            return StrictMath.hypot(x - markX, y - markY);
        }

        public Polygon shape() {
            return shape;
        }
    }

    private final String name;
    private final List<Fixed> fixed;
    private final List<Box> boxes;
    private final double startX;
    private final double startY;
    private final double startHeading;
    private final double experimenterDistance;

    private World(String name, List<Fixed> fixed, List<Box> boxes, double startX, double startY, double startHeading,
            double experimenterDistance) {
        this.name = name;
        this.fixed = List.copyOf(fixed);
        this.boxes = List.copyOf(boxes);
        this.startX = startX;
        this.startY = startY;
        this.startHeading = startHeading;
        this.experimenterDistance = experimenterDistance;
    }

    /** A square room of side {@code 2 * halfSize} centred on the origin, nothing in it, the robot at the origin. */
    public static World emptyRoom(double halfSize) {
        return parse("room " + -halfSize + " " + -halfSize + " " + halfSize + " " + halfSize, "empty room");
    }

    /**
     * Reads a world file.
     *
     * @throws WorldFileException naming the file and line of what is wrong, or the file when it cannot be read
     */
    public static World read(Path file) {
        String text;
        try {
            text = Files.readString(file, StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw new WorldFileException(file.toString(), "cannot be read: " + e.getMessage(), e);
        }
        return parse(text, file.toString());
    }

    /**
     * Reads a world from {@code text}; {@code source} names it in errors.
     *
     * @throws WorldFileException naming {@code source} and the line of what is wrong
     */
    public static World parse(String text, String source) {
        List<Fixed> fixed = new ArrayList<>();
        List<Box> boxes = new ArrayList<>();
        Set<String> names = new HashSet<>();
        double[] start = {0, 0, 0};
        boolean startSeen = false;
        double experimenter = Double.POSITIVE_INFINITY;
        String[] lines = text.split("\r?\n", -1);
        for (int n = 0; n < lines.length; n++) {
            int lineNo = n + 1;
            String line = lines[n];
            int hash = line.indexOf('#');
            if (hash >= 0) {
                line = line.substring(0, hash);
            }
            String[] t = line.strip().split("\\s+");
            if (t.length == 0 || t[0].isEmpty()) {
                continue;
            }
            Integer colour = null;
            for (int k = 1; k < t.length; k++) {
                if (t[k].equals("colour")) {
                    if (k != t.length - 2) {
                        throw new Line(source, lineNo, t).error("'colour RRGGBB' ends a line, once");
                    }
                    colour = new Line(source, lineNo, t).colour(k + 1);
                    t = java.util.Arrays.copyOf(t, k);
                    break;
                }
            }
            Line l = new Line(source, lineNo, t);
            if (colour != null && (t[0].equals("start") || t[0].equals("experimenter"))) {
                throw l.error("'" + t[0] + "' has no colour");
            }
            int fixedColour = colour != null ? colour : Integer.parseInt(FIXED_COLOUR_HEX, 16);
            switch (t[0]) {
                case "room" -> {
                    l.arity(5, 5);
                    double x0 = Math.min(l.num(1), l.num(3));
                    double x1 = Math.max(l.num(1), l.num(3));
                    double y0 = Math.min(l.num(2), l.num(4));
                    double y1 = Math.max(l.num(2), l.num(4));
                    if (!(x1 > x0) || !(y1 > y0)) {
                        throw l.error("a room needs an area, not " + (x1 - x0) + " x " + (y1 - y0) + " m");
                    }
                    double w = WALL_THICKNESS;
                    fixed.add(new Fixed("wall south", Polygon.box(x0 - w, y0 - w, x1 + w, y0), fixedColour));
                    fixed.add(new Fixed("wall north", Polygon.box(x0 - w, y1, x1 + w, y1 + w), fixedColour));
                    fixed.add(new Fixed("wall west", Polygon.box(x0 - w, y0, x0, y1), fixedColour));
                    fixed.add(new Fixed("wall east", Polygon.box(x1, y0, x1 + w, y1), fixedColour));
                }
                case "wall" -> {
                    l.arity(5, 5);
                    double x0 = l.num(1);
                    double y0 = l.num(2);
                    double x1 = l.num(3);
                    double y1 = l.num(4);
                    double len = StrictMath.hypot(x1 - x0, y1 - y0);
                    if (!(len > 0)) {
                        throw l.error("a wall needs two different ends");
                    }
                    fixed.add(new Fixed("wall " + (fixed.size() + 1), Polygon.rectangle((x0 + x1) / 2, (y0 + y1) / 2,
                            WALL_THICKNESS, len, StrictMath.atan2(y1 - y0, x1 - x0)), fixedColour));
                }
                case "obstacle" -> {
                    l.arity(6, 7);
                    String name = l.name(1, names);
                    fixed.add(new Fixed(name, Polygon.rectangle(l.num(2), l.num(3), l.positive(4, "width"),
                            l.positive(5, "depth"), Math.toRadians(l.optional(6, 0))), fixedColour));
                }
                case "box" -> {
                    l.arity(7, 9);
                    String name = l.name(1, names);
                    boolean heavy = l.kind(2, name);
                    double mass = t.length > 8 ? l.positive(8, "mass") : DEFAULT_LIGHT_MASS;
                    addBox(l, boxes, fixed, new Box(name, heavy, false, l.num(3), l.num(4), l.positive(5, "width"),
                            l.positive(6, "depth"), Math.toRadians(l.optional(7, 0)), mass, boxColour(colour, heavy)));
                }
                case "drum" -> {
                    l.arity(6, 7);
                    String name = l.name(1, names);
                    boolean heavy = l.kind(2, name);
                    double d = l.positive(5, "diameter");
                    double mass = t.length > 6 ? l.positive(6, "mass") : DEFAULT_LIGHT_MASS;
                    addBox(l, boxes, fixed, new Box(name, heavy, true, l.num(3), l.num(4), d, d, 0, mass,
                            boxColour(colour, heavy)));
                }
                case "column" -> {
                    l.arity(5, 5);
                    String name = l.name(1, names);
                    fixed.add(new Fixed(name, Polygon.circle(l.num(2), l.num(3), l.positive(4, "diameter")), fixedColour));
                }
                case "start" -> {
                    l.arity(4, 4);
                    if (startSeen) {
                        throw l.error("a second start pose");
                    }
                    startSeen = true;
                    start = new double[] {l.num(1), l.num(2), Math.toRadians(l.num(3))};
                }
                case "experimenter" -> {
                    l.arity(2, 2);
                    experimenter = l.positive(1, "distance");
                }
                default -> throw l.error("unknown item '" + t[0]
                        + "' (room, wall, obstacle, column, box, drum, start, experimenter)");
            }
        }
        return new World(source, fixed, boxes, start[0], start[1], start[2], experimenter);
    }

    private static int boxColour(Integer colour, boolean heavy) {
        return colour != null ? colour : Integer.parseInt(heavy ? HEAVY_COLOUR_HEX : LIGHT_COLOUR_HEX, 16);
    }

    /** Adds a box or drum on its mark, which must be free. */
    private static void addBox(Line l, List<Box> boxes, List<Fixed> fixed, Box b) {
        for (Fixed f : fixed) {
            if (f.shape().overlaps(b.shape())) {
                throw l.error(l.t[0] + " '" + b.name() + "' overlaps " + f.name());
            }
        }
        for (Box o : boxes) {
            if (o.shape().overlaps(b.shape())) {
                throw l.error(l.t[0] + " '" + b.name() + "' overlaps " + o.name());
            }
        }
        boxes.add(b);
    }

    /** One line's words, with the reading of numbers and names that names the line in errors. */
    private record Line(String source, int number, String[] t) {
        WorldFileException error(String problem) {
            return new WorldFileException(source, number, problem);
        }

        void arity(int min, int max) {
            if (t.length < min || t.length > max) {
                throw error("'" + t[0] + "' takes " + (min == max ? (min - 1) + "" : (min - 1) + " to " + (max - 1))
                        + " values, not " + (t.length - 1) + ": " + String.join(" ", t));
            }
        }

        double num(int i) {
            try {
                double v = Double.parseDouble(t[i]);
                if (!Double.isFinite(v)) {
                    throw error("value " + i + " of '" + t[0] + "' is not finite: " + t[i]);
                }
                return v;
            } catch (NumberFormatException e) {
                throw error("value " + i + " of '" + t[0] + "' is not a number: '" + t[i] + "'");
            }
        }

        double optional(int i, double fallback) {
            return i < t.length ? num(i) : fallback;
        }

        double positive(int i, String what) {
            double v = num(i);
            if (!(v > 0)) {
                throw error("the " + what + " of '" + t[0] + "' must be > 0, not " + t[i]);
            }
            return v;
        }

        int colour(int i) {
            if (i >= t.length || !t[i].matches("[0-9a-fA-F]{6}")) {
                throw error("a colour is six hexadecimal digits RRGGBB, not '" + (i < t.length ? t[i] : "") + "'");
            }
            return Integer.parseInt(t[i], 16);
        }

        /** light (false) or heavy (true). */
        boolean kind(int i, String item) {
            return switch (t[i]) {
                case "light" -> false;
                case "heavy" -> true;
                default -> throw error(t[0] + " '" + item + "' is '" + t[i] + "', not light or heavy");
            };
        }

        String name(int i, Set<String> names) {
            String n = t[i];
            if (!names.add(n)) {
                throw error("a second item named '" + n + "'");
            }
            return n;
        }
    }

    /** A fresh world in its start state (boxes on their marks). */
    public World copy() {
        List<Box> b = new ArrayList<>();
        for (Box x : boxes) {
            Box c = new Box(x);
            c.moveTo(x.markX, x.markY);
            b.add(c);
        }
        return new World(name, fixed, b, startX, startY, startHeading, experimenterDistance);
    }

    /**
     * This world in its start state with the robot starting at ({@code x}, {@code y}) heading
     * {@code heading} radians instead.
     *
     * @throws IllegalArgumentException if a coordinate is not finite
     */
    public World withStart(double x, double y, double heading) {
        if (!Double.isFinite(x) || !Double.isFinite(y) || !Double.isFinite(heading)) {
            throw new IllegalArgumentException("start pose " + x + " " + y + " " + heading + " is not finite");
        }
        World w = copy();
        return new World(name, fixed, w.boxes, x, y, heading, experimenterDistance);
    }

    /** Where the world came from (its file, or a description). */
    public String name() {
        return name;
    }

    public List<Fixed> fixed() {
        return fixed;
    }

    public List<Box> boxes() {
        return boxes;
    }

    /** The box of that name, or null. */
    public Box box(String boxName) {
        for (Box b : boxes) {
            if (b.name.equals(boxName)) {
                return b;
            }
        }
        return null;
    }

    public double startX() {
        return startX;
    }

    public double startY() {
        return startY;
    }

    /** Radians. */
    public double startHeading() {
        return startHeading;
    }

    /** The experimenter's distance, or infinity when there is none. */
    public double experimenterDistance() {
        return experimenterDistance;
    }

    /**
     * The distance from (ox, oy) along {@code direction} (radians) to the first surface, or
     * {@link Double#POSITIVE_INFINITY}.
     */
    public double raycast(double ox, double oy, double direction) {
        double dx = StrictMath.cos(direction);
        double dy = StrictMath.sin(direction);
        double best = Double.POSITIVE_INFINITY;
        for (Fixed f : fixed) {
            best = Math.min(best, f.shape().raycast(ox, oy, dx, dy));
        }
        for (Box b : boxes) {
            best = Math.min(best, b.shape.raycast(ox, oy, dx, dy));
        }
        return best;
    }

    /**
     * What a ray from (ox, oy) along {@code direction} (radians) hits first within {@code reach} m,
     * or null.
     */
    public Hit raycastHit(double ox, double oy, double direction, double reach) {
        double dx = StrictMath.cos(direction);
        double dy = StrictMath.sin(direction);
        Hit best = null;
        for (Fixed f : fixed) {
            double d = f.shape().raycast(ox, oy, dx, dy);
            if (d <= reach && (best == null || d < best.distance())) {
                best = new Hit(d, f, f.colour());
            }
        }
        for (Box b : boxes) {
            double d = b.shape.raycast(ox, oy, dx, dy);
            if (d <= reach && (best == null || d < best.distance())) {
                best = new Hit(d, b, b.colour);
            }
        }
        return best;
    }

    /** The first fixed item {@code shape} overlaps, or null. */
    public Fixed fixedOverlap(Polygon shape) {
        for (Fixed f : fixed) {
            if (f.shape().overlaps(shape)) {
                return f;
            }
        }
        return null;
    }

    /** The first box other than {@code except} that {@code shape} overlaps, or null. */
    public Box boxOverlap(Polygon shape, Box except) {
        for (Box b : boxes) {
            if (b != except && b.shape.overlaps(shape)) {
                return b;
            }
        }
        return null;
    }

    /**
     * Moves a light box by (dx, dy) if it then overlaps no fixed item; a light box in its way is
     * pushed along by the same shift (a short chain of them, at most {@value #CHAIN} boxes), a heavy
     * one stops it. The pusher itself is the caller's to check.
     *
     * @return whether the box moved
     */
    boolean tryMove(Box b, double dx, double dy) {
        return tryMove(b, dx, dy, CHAIN);
    }

    private static final int CHAIN = 3;

    private boolean tryMove(Box b, double dx, double dy, int chain) {
        if (b.heavy || chain == 0) {
            return false;
        }
        Polygon moved = b.shapeAt(b.x + dx, b.y + dy);
        if (fixedOverlap(moved) != null) {
            return false;
        }
        List<Box> inTheWay = new ArrayList<>();
        for (Box o : boxes) {
            if (o != b && o.shape.overlaps(moved)) {
                inTheWay.add(o);
            }
        }
        double[][] before = new double[inTheWay.size()][];
        for (int i = 0; i < inTheWay.size(); i++) {
            Box o = inTheWay.get(i);
            before[i] = new double[] {o.x, o.y};
            if (!tryMove(o, dx, dy, chain - 1)) {
                for (int j = 0; j < i; j++) {
                    inTheWay.get(j).moveTo(before[j][0], before[j][1]);
                }
                return false;
            }
        }
        b.moveTo(b.x + dx, b.y + dy);
        return true;
    }

    /** Puts a box back on its mark if that place is free of {@code keepOut} and the other boxes. */
    boolean tryReset(Box b, Polygon keepOut) {
        Polygon atMark = b.shapeAt(b.markX, b.markY);
        if (atMark.overlaps(keepOut) || boxOverlap(atMark, b) != null) {
            return false;
        }
        b.moveTo(b.markX, b.markY);
        return true;
    }

    @Override
    public String toString() {
        return String.format(Locale.ROOT, "World[%s: %d fixed, %d boxes, start %.2f %.2f %.1f°]", name, fixed.size(),
                boxes.size(), startX, startY, Math.toDegrees(startHeading));
    }
}
