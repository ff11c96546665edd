package macs.ofai.learning.esgm.simulator;

import java.io.BufferedReader;
import java.io.BufferedWriter;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import macs.ofai.esgm.AttributeValuePair;
import macs.ofai.esgm.BasicValue;
import macs.ofai.esgm.EntityFrame;
import macs.ofai.esgm.ValueKind;

/**
 * What an ESGM serves: named streams of time-stamped EntityFrames, in the order of their
 * positions, and (for the tests and the README) the behaviour applications the script contains.
 *
 * <p>The frames are kept exactly as written, bad ones included: a script may on purpose hold frames
 * with missing attributes, wrong value kinds, unknown entity names or falling stamps, to show how
 * the bridge copes.
 *
 * <p>Text form ({@link #write}, {@link #read}; UTF-8, fields separated by one TAB, '#' starts a
 * comment line), read by the C++ omniORB peer too:
 * <pre>
 * stream  &lt;name&gt;  &lt;entity&gt;
 * frame   &lt;stream&gt;  &lt;stamp&gt;  &lt;entity&gt;  [&lt;attribute&gt;  &lt;kind&gt;  &lt;value&gt;]...
 * application  &lt;behaviour&gt;  &lt;begin&gt;  &lt;end&gt;  &lt;outcome&gt;
 * </pre>
 * where kind is b (boolean: true/false), l (long), L (long long), d (double, Java's
 * {@code Double.toString}, which reads back exactly) or s (string, no TAB or line break). A
 * frame's position is its index among the frames of its stream.
 */
public final class SimulationScript {

    /** One frame of a stream. */
    public record Frame(long stamp, EntityFrame frame) {
    }

    /** A stream: name, the entity its frames are meant to carry, and its frames. */
    public record Stream(String name, String entity, List<Frame> frames) {
        public Stream {
            frames = List.copyOf(frames);
        }
    }

    /**
     * A behaviour application the script contains: the stamps of its first and last active
     * behaviour-state frames, and the outcome it was scripted to have (e.g. "lifted").
     */
    public record Application(String behaviour, long begin, long end, String outcome) {
    }

    private final List<Stream> streams;
    private final List<Application> applications;

    public SimulationScript(List<Stream> streams, List<Application> applications) {
        this.streams = List.copyOf(streams);
        this.applications = List.copyOf(applications);
    }

    public List<Stream> streams() {
        return streams;
    }

    public List<Application> applications() {
        return applications;
    }

    /** The stream of that name, or null. */
    public Stream stream(String name) {
        for (Stream s : streams) {
            if (s.name().equals(name)) {
                return s;
            }
        }
        return null;
    }

    /** The latest stamp of any frame. */
    public long lastStamp() {
        long last = Long.MIN_VALUE;
        for (Stream s : streams) {
            for (Frame f : s.frames()) {
                last = Math.max(last, f.stamp());
            }
        }
        return last;
    }

    /** The earliest stamp of any frame. */
    public long firstStamp() {
        long first = Long.MAX_VALUE;
        for (Stream s : streams) {
            for (Frame f : s.frames()) {
                first = Math.min(first, f.stamp());
            }
        }
        return first;
    }

    /** Builds a script stream by stream. */
    public static final class Builder {
        private final Map<String, String> entities = new LinkedHashMap<>();
        private final Map<String, List<Frame>> frames = new LinkedHashMap<>();
        private final List<Application> applications = new ArrayList<>();

        /** Declares a stream (streams are listed in declaration order). */
        public Builder stream(String name, String entity) {
            checkText(name, "stream name");
            checkText(entity, "entity name");
            if (entities.putIfAbsent(name, entity) != null) {
                throw new IllegalArgumentException("stream '" + name + "' declared twice");
            }
            frames.put(name, new ArrayList<>());
            return this;
        }

        /** Appends a frame to a declared stream. */
        public Builder frame(String stream, long stamp, EntityFrame frame) {
            List<Frame> l = frames.get(stream);
            if (l == null) {
                throw new IllegalArgumentException("frame for undeclared stream '" + stream + "'");
            }
            l.add(new Frame(stamp, frame));
            return this;
        }

        public Builder application(String behaviour, long begin, long end, String outcome) {
            applications.add(new Application(behaviour, begin, end, outcome));
            return this;
        }

        public SimulationScript build() {
            List<Stream> s = new ArrayList<>();
            entities.forEach((name, entity) -> s.add(new Stream(name, entity, frames.get(name))));
            return new SimulationScript(s, applications);
        }
    }

    private static void checkText(String s, String what) {
        if (s == null || s.isEmpty() || s.indexOf('\t') >= 0 || s.indexOf('\n') >= 0 || s.indexOf('\r') >= 0) {
            throw new IllegalArgumentException(what + " must be non-empty, without TAB or line break: '" + s + "'");
        }
    }

    // ------------------------------------------------------------------ text form

    /** Writes the text form (see the class comment). */
    public void write(Path file) throws IOException {
        try (BufferedWriter w = Files.newBufferedWriter(file, StandardCharsets.UTF_8)) {
            w.write("# ESGM simulation script: stream/frame/application lines, TAB-separated\n");
            for (Stream s : streams) {
                w.write("stream\t" + s.name() + "\t" + s.entity() + "\n");
            }
            for (Application a : applications) {
                w.write("application\t" + a.behaviour() + "\t" + a.begin() + "\t" + a.end() + "\t" + a.outcome() + "\n");
            }
            StringBuilder b = new StringBuilder();
            for (Stream s : streams) {
                for (Frame f : s.frames()) {
                    b.setLength(0);
                    b.append("frame\t").append(s.name()).append('\t').append(f.stamp()).append('\t')
                            .append(f.frame().name);
                    for (AttributeValuePair p : f.frame().attributes) {
                        b.append('\t').append(p.attribute).append('\t');
                        appendValue(b, p.value);
                    }
                    b.append('\n');
                    w.write(b.toString());
                }
            }
        }
    }

    private static void appendValue(StringBuilder b, BasicValue v) {
        switch (v.discriminator().value()) {
            case ValueKind._VK_BOOLEAN -> b.append("b\t").append(v.bool_value());
            case ValueKind._VK_LONG -> b.append("l\t").append(v.long_value());
            case ValueKind._VK_LONGLONG -> b.append("L\t").append(v.longlong_value());
            case ValueKind._VK_DOUBLE -> b.append("d\t").append(Double.toString(v.double_value()));
            case ValueKind._VK_STRING -> {
                checkText(v.string_value(), "string value");
                b.append("s\t").append(v.string_value());
            }
            default -> throw new IllegalArgumentException("unknown value kind " + v.discriminator().value());
        }
    }

    /**
     * Reads the text form.
     *
     * @throws IOException if the file cannot be read or a line is malformed (the message names
     *                     the file and the line)
     */
    public static SimulationScript read(Path file) throws IOException {
        Builder b = new Builder();
        try (BufferedReader r = Files.newBufferedReader(file, StandardCharsets.UTF_8)) {
            String line;
            int n = 0;
            while ((line = r.readLine()) != null) {
                n++;
                if (line.isEmpty() || line.startsWith("#")) {
                    continue;
                }
                try {
                    parseLine(b, line.split("\t", -1));
                } catch (RuntimeException e) {
                    throw new IOException(file + " line " + n + ": " + e.getMessage(), e);
                }
            }
        }
        return b.build();
    }

    private static void parseLine(Builder b, String[] f) {
        switch (f[0]) {
            case "stream" -> {
                need(f, 3, 3);
                b.stream(f[1], f[2]);
            }
            case "application" -> {
                need(f, 5, 5);
                b.application(f[1], Long.parseLong(f[2]), Long.parseLong(f[3]), f[4]);
            }
            case "frame" -> {
                if (f.length < 4 || (f.length - 4) % 3 != 0) {
                    throw new IllegalArgumentException("a frame line needs stream, stamp, entity and triples of "
                            + "attribute, kind, value");
                }
                AttributeValuePair[] pairs = new AttributeValuePair[(f.length - 4) / 3];
                for (int i = 0; i < pairs.length; i++) {
                    int k = 4 + 3 * i;
                    pairs[i] = new AttributeValuePair(f[k], parseValue(f[k + 1], f[k + 2]));
                }
                b.frame(f[1], Long.parseLong(f[2]), new EntityFrame(f[3], pairs));
            }
            default -> throw new IllegalArgumentException("unknown line kind '" + f[0] + "'");
        }
    }

    private static void need(String[] f, int min, int max) {
        if (f.length < min || f.length > max) {
            throw new IllegalArgumentException("'" + f[0] + "' line needs " + min + " fields, has " + f.length);
        }
    }

    private static BasicValue parseValue(String kind, String text) {
        BasicValue v = new BasicValue();
        switch (kind) {
            case "b" -> {
                if (!text.equals("true") && !text.equals("false")) {
                    throw new IllegalArgumentException("not a boolean: '" + text + "'");
                }
                v.bool_value(Boolean.parseBoolean(text));
            }
            case "l" -> v.long_value(Integer.parseInt(text));
            case "L" -> v.longlong_value(Long.parseLong(text));
            case "d" -> v.double_value(Double.parseDouble(text));
            case "s" -> v.string_value(text);
            default -> throw new IllegalArgumentException("unknown value kind '" + kind + "' (b, l, L, d, s)");
        }
        return v;
    }

    /** The streams as an unmodifiable map by name. */
    public Map<String, Stream> streamMap() {
        Map<String, Stream> m = new LinkedHashMap<>();
        streams.forEach(s -> m.put(s.name(), s));
        return Collections.unmodifiableMap(m);
    }
}
