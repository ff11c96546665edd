package macs.ofai.tools;

import java.io.IOException;
import java.lang.reflect.Field;
import java.lang.reflect.Modifier;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import macs.ofai.learning.parameters.Parameter;
import macs.ofai.learning.parameters.ParameterFamily;
import macs.ofai.learning.parameters.ParameterGroup;

/**
 * The documented parameter tables of the modules, rendered from their {@link ParameterSchema}
 * declarations into the README files between the markers
 * {@code <!-- parameters: <module class> -->} and {@code <!-- end parameters -->}
 * ({@code <!-- parameters: common -->} for {@link ModuleParameters#COMMON}). A test checks every
 * README against the declarations; after changing a declaration, refresh the tables with
 *
 * <pre>{@code bin/ModuleManager --class macs.ofai.tools.ParameterTables --write learning-modules/README.md}</pre>
 *
 * (and {@code esgm-bridge/README.md} with the esgm-bridge classes on the class path).
 */
public final class ParameterTables {

    /** Opens a table: the module class, or "common". */
    private static final Pattern BLOCK = Pattern.compile(
            "(<!-- parameters: ([\\w.$]+) -->\\n)(.*?)(<!-- end parameters -->)", Pattern.DOTALL);

    private ParameterTables() {
    }

    /** Returns the Markdown tables of {@code schema}: its own group, then one per further group. */
    public static String render(ParameterSchema schema) {
        StringBuilder b = new StringBuilder();
        List<ParameterGroup> groups = schema.groups();
        for (int i = 0; i < groups.size(); i++) {
            ParameterGroup g = groups.get(i);
            if (i > 0) {
                b.append("\nWith ").append(g.title()).append(":\n\n");
            }
            b.append(table(g));
        }
        return b.toString();
    }

    /** Returns the Markdown table of one group. */
    public static String table(ParameterGroup g) {
        StringBuilder b = new StringBuilder("| parameter | value | default | meaning |\n| --- | --- | --- | --- |\n");
        for (Parameter<?> p : g.parameters()) {
            b.append("| `").append(p.name()).append("` | ").append(cell(p.typeDescription())).append(" | ")
                    .append(cell(p.defaultDescription())).append(" | ").append(cell(p.description())).append(" |\n");
        }
        for (ParameterFamily<?> f : g.families()) {
            b.append("| `").append(f.pattern()).append("` | ").append(cell(f.typeDescription())).append(" | — | ")
                    .append(cell(f.description())).append(" |\n");
        }
        return b.toString();
    }

    private static String cell(String s) {
        return s.replace("|", "\\|").replace("\n", " ");
    }

    /**
     * Returns the schema of {@code moduleClass} (its {@code public static final ParameterSchema
     * PARAMETERS}), or the common group's where it is "common".
     *
     * @throws IllegalArgumentException if the class has no such field
     */
    public static String renderFor(String moduleClass) {
        if (moduleClass.equals("common")) {
            return table(ModuleParameters.COMMON);
        }
        try {
            Class<?> c = Class.forName(moduleClass, false, ParameterTables.class.getClassLoader());
            Field f = c.getField("PARAMETERS");
            if (!Modifier.isStatic(f.getModifiers()) || f.getType() != ParameterSchema.class) {
                throw new IllegalArgumentException(moduleClass + ".PARAMETERS is not a static ParameterSchema");
            }
            return render((ParameterSchema) f.get(null));
        } catch (ReflectiveOperationException e) {
            throw new IllegalArgumentException(moduleClass + " has no public static ParameterSchema PARAMETERS: " + e, e);
        }
    }

    /** A table in a README that is not what the declarations give. */
    public record Mismatch(Path file, int line, String module, String written, String declared) {
        @Override
        public String toString() {
            return file + " line " + line + ": the parameter table of " + module
                    + " differs from its declarations; it should read:\n" + declared;
        }
    }

    /** Returns the tables of {@code readme} that differ from their modules' declarations. */
    public static List<Mismatch> check(Path readme) throws IOException {
        String text = Files.readString(readme, StandardCharsets.UTF_8);
        List<Mismatch> out = new ArrayList<>();
        Matcher m = BLOCK.matcher(text);
        while (m.find()) {
            String declared = renderFor(m.group(2));
            if (!m.group(3).equals(declared)) {
                int line = 1 + (int) text.substring(0, m.start()).chars().filter(c -> c == '\n').count();
                out.add(new Mismatch(readme, line, m.group(2), m.group(3), declared));
            }
        }
        return out;
    }

    /** Returns the modules whose tables {@code readme} holds, in order. */
    public static List<String> modules(Path readme) throws IOException {
        List<String> out = new ArrayList<>();
        Matcher m = BLOCK.matcher(Files.readString(readme, StandardCharsets.UTF_8));
        while (m.find()) {
            out.add(m.group(2));
        }
        return out;
    }

    /** Rewrites every table of {@code readme} from the declarations (atomically); returns how many changed. */
    public static int write(Path readme) throws IOException {
        String text = Files.readString(readme, StandardCharsets.UTF_8);
        Matcher m = BLOCK.matcher(text);
        StringBuilder b = new StringBuilder();
        int changed = 0;
        while (m.find()) {
            String declared = renderFor(m.group(2));
            changed += m.group(3).equals(declared) ? 0 : 1;
            m.appendReplacement(b, Matcher.quoteReplacement(m.group(1) + declared + m.group(4)));
        }
        m.appendTail(b);
        if (changed > 0) {
            macs.ofai.learning.io.AtomicFile.writeString(readme, b.toString());
        }
        return changed;
    }

    /**
     * {@code ParameterTables --check|--write README.md...}: checks (status 1 on a difference) or
     * rewrites the tables.
     */
    public static void main(String[] args) throws IOException {
        if (args.length < 2 || !(args[0].equals("--check") || args[0].equals("--write"))) {
            System.err.println("usage: ParameterTables --check|--write README.md...");
            System.exit(2);
        }
        int status = 0;
        for (int i = 1; i < args.length; i++) {
            Path f = Path.of(args[i]);
            if (args[0].equals("--write")) {
                System.out.println(f + ": " + write(f) + " table(s) rewritten");
            } else {
                for (Mismatch x : check(f)) {
                    System.out.println(x);
                    status = 1;
                }
            }
        }
        System.exit(status);
    }
}
