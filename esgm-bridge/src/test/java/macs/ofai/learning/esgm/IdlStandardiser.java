package macs.ofai.learning.esgm;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * Makes a standard-conforming copy of an IDL file for IDL compilers that refuse a struct used in
 * a sequence before its definition (omniidl among them; spec 4.1): the definition of every
 * forward-declared struct, with the comment just above it, replaces the forward declaration.
 * Nothing else changes, so the types, their repository IDs and the wire format (CDR marshals a
 * struct member by member, whatever the order of declaration) stay the same. It is a pure move
 * only if the definition uses nothing declared between the two places, which value.idl keeps to;
 * the copy is checked by compiling it.
 */
final class IdlStandardiser {
    private IdlStandardiser() {
    }

    private static final Pattern FORWARD = Pattern.compile("(?m)^[ \\t]*struct[ \\t]+(\\w+)[ \\t]*;[^\\n]*\\n");

    /** The standardised text of {@code idl}. @throws IllegalArgumentException if a forward-declared struct is never defined */
    static String standardise(String idl) {
        String s = idl;
        Matcher m = FORWARD.matcher(s);
        while (m.find()) {
            String name = m.group(1);
            Matcher def = Pattern.compile("(?m)^([ \\t]*/\\*\\*[^\\n]*\\*/[ \\t]*\\n)?[ \\t]*struct[ \\t]+" + name + "[ \\t]*\\{")
                    .matcher(s);
            if (!def.find(m.end())) {
                throw new IllegalArgumentException("struct " + name + " is forward-declared but never defined");
            }
            int end = endOfDefinition(s, def.end() - 1, name);
            String definition = s.substring(def.start(), end);
            s = s.substring(0, m.start()) + definition + s.substring(m.end(), def.start()) + s.substring(end);
            m = FORWARD.matcher(s);
        }
        return s;
    }

    /** The index after "};\n" closing the brace at {@code open}. */
    private static int endOfDefinition(String s, int open, String name) {
        int depth = 0;
        for (int i = open; i < s.length(); i++) {
            char c = s.charAt(i);
            if (c == '{') {
                depth++;
            } else if (c == '}' && --depth == 0) {
                int semi = s.indexOf(';', i);
                int nl = s.indexOf('\n', semi);
                return nl < 0 ? s.length() : nl + 1;
            }
        }
        throw new IllegalArgumentException("struct " + name + " has no closing brace");
    }

    /** Writes the standardised copies of every .idl file of {@code from} into {@code to}. */
    static void standardiseDirectory(Path from, Path to) throws IOException {
        Files.createDirectories(to);
        try (var files = Files.list(from)) {
            for (Path f : (Iterable<Path>) files.filter(p -> p.toString().endsWith(".idl"))::iterator) {
                String text = Files.readString(f, StandardCharsets.UTF_8);
                Files.writeString(to.resolve(f.getFileName()), standardise(text), StandardCharsets.UTF_8);
            }
        }
    }
}
