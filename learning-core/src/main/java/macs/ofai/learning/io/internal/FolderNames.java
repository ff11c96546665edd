package macs.ofai.learning.io.internal;

import java.io.ByteArrayOutputStream;
import java.nio.ByteBuffer;
import java.nio.charset.CharacterCodingException;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.StandardCharsets;
import java.util.Set;

import macs.ofai.learning.data.IdentifierException;
import macs.ofai.learning.data.Identifiers;

/**
 * The file or folder name of an ID (DESIGN.md section 3): the ID itself, spaces and unicode kept,
 * with every character that is unsafe in a file name percent-encoded as the {@code %XX} of its
 * UTF-8 bytes, so that no ID can name a path outside its folder.
 *
 * <p>Encoded are: {@code '/'}, {@code '\\'}, NUL and every other control character (C0, DEL, C1),
 * {@code '%'} itself, the characters Windows refuses in names ({@code : * ? " < > |}), and a
 * leading {@code '.'} — so {@code "."} and {@code ".."} become {@code "%2E"} and
 * {@code "%2E."}, and no encoded name starts with a dot. Names starting with a dot are thereby
 * free for the writers' own temporary files and folders, which readers ignore. A caller may also
 * pass reserved names (such as {@code partitioners}): an ID equal to one of them, ignoring case,
 * gets its first character encoded, so it cannot be confused with the reserved folder.
 *
 * <p>{@link #decode(String, Set)} is the exact inverse on the names {@code encode} gives, and
 * refuses every other name: a {@code '%'} not followed by two hex digits, bytes that are not
 * UTF-8, and any name that is not the canonical encoding of the ID it decodes to — lower-case hex
 * ({@code ts%2f03}, where {@code encode} writes {@code ts%2F03}), a character encoded that needs
 * no encoding ({@code %41}), one left plain that must be encoded — so that one ID has exactly one
 * folder name. The decoded ID must obey {@link Identifiers}; one in another normalisation form
 * than NFC (as macOS stores names) is returned in NFC.
 */
public final class FolderNames {
    /**
     * The longest encoded name, in UTF-8 bytes. File systems (ext4, XFS, NTFS) accept 255; the
     * rest is kept free for the writers' temporary names ({@code .<name>.new-<16 hex digits>},
     * {@code .<name>.xml.tmp-…}), which must hold the whole name to allow recovery after a crash.
     */
    public static final int MAX_NAME_BYTES = 200;

    private static final char[] HEX = "0123456789ABCDEF".toCharArray();

    private FolderNames() {
    }

    /**
     * The folder name of {@code id}.
     *
     * @throws IllegalArgumentException if {@code id} is null or empty, or its encoded name exceeds
     *                                  {@link #MAX_NAME_BYTES} bytes
     */
    public static String encode(String id) {
        return encode(id, Set.of());
    }

    /**
     * The folder name of {@code id}, where an ID equal (ignoring case) to one of {@code reserved}
     * has its first character encoded.
     *
     * @throws IllegalArgumentException if {@code id} is null or empty, or its encoded name exceeds
     *                                  {@link #MAX_NAME_BYTES} bytes
     */
    public static String encode(String id, Set<String> reserved) {
        if (id == null || id.isEmpty()) {
            throw new IllegalArgumentException("an empty ID has no folder name");
        }
        boolean isReserved = false;
        for (String r : reserved) {
            if (r.equalsIgnoreCase(id)) {
                isReserved = true;
                break;
            }
        }
        StringBuilder sb = new StringBuilder(id.length() + 8);
        for (int i = 0; i < id.length(); ) {
            int cp = id.codePointAt(i);
            int n = Character.charCount(cp);
            if (Character.isSurrogate((char) cp) && n == 1) {
                throw new IllegalArgumentException("ID '" + abbreviate(id) + "' holds an unpaired surrogate"
                        + " at position " + i + " and has no file name");
            }
            if (mustEncode(cp, i) || (i == 0 && isReserved)) {
                appendEncoded(sb, id.substring(i, i + n));
            } else {
                sb.appendCodePoint(cp);
            }
            i += n;
        }
        String name = sb.toString();
        int bytes = name.getBytes(StandardCharsets.UTF_8).length;
        if (bytes > MAX_NAME_BYTES) {
            throw new IllegalArgumentException("ID '" + abbreviate(id) + "' is too long for a folder name ("
                    + bytes + " bytes encoded, at most " + MAX_NAME_BYTES + ")");
        }
        return name;
    }

    private static boolean mustEncode(int cp, int index) {
        return cp < 0x20 || (cp >= 0x7F && cp <= 0x9F)
                || cp == '/' || cp == '\\' || cp == '%'
                || cp == ':' || cp == '*' || cp == '?' || cp == '"' || cp == '<' || cp == '>' || cp == '|'
                || (cp == '.' && index == 0);
    }

    private static void appendEncoded(StringBuilder sb, String s) {
        byte[] b = s.getBytes(StandardCharsets.UTF_8);
        for (byte x : b) {
            sb.append('%').append(HEX[(x >> 4) & 0xF]).append(HEX[x & 0xF]);
        }
    }

    /**
     * The ID whose folder name is {@code name}, encoded without reserved names: see
     * {@link #decode(String, Set)}.
     */
    public static String decode(String name) {
        return decode(name, Set.of());
    }

    /**
     * The ID whose folder name is {@code name}: the inverse of {@link #encode(String, Set)} with
     * the same {@code reserved} names, in NFC.
     *
     * @throws IllegalArgumentException if a {@code '%'} is not followed by two hex digits, the
     *                                  encoded bytes are not UTF-8, the name is not the canonical
     *                                  encoding of its ID, or the ID is not valid ({@link Identifiers})
     */
    public static String decode(String name, Set<String> reserved) {
        String raw = percentDecode(name);
        String canonical;
        try {
            canonical = encode(raw, reserved);
        } catch (IllegalArgumentException e) {
            throw new IllegalArgumentException("folder name '" + Identifiers.printable(name) + "': " + e.getMessage(), e);
        }
        if (!canonical.equals(name)) {
            throw new IllegalArgumentException("folder name '" + Identifiers.printable(name)
                    + "' is not the canonical encoding of its ID (that is '" + Identifiers.printable(canonical)
                    + "'): not written by this program; rename it");
        }
        try {
            return Identifiers.normalize("ID", raw);
        } catch (IdentifierException e) {
            throw new IllegalArgumentException("folder name '" + Identifiers.printable(name) + "': " + e.getMessage(), e);
        }
    }

    private static String percentDecode(String name) {
        if (name.indexOf('%') < 0) {
            return name;
        }
        StringBuilder sb = new StringBuilder(name.length());
        ByteArrayOutputStream pending = new ByteArrayOutputStream();
        for (int i = 0; i < name.length(); ) {
            char c = name.charAt(i);
            if (c == '%') {
                int hi = i + 1 < name.length() ? Character.digit(name.charAt(i + 1), 16) : -1;
                int lo = i + 2 < name.length() ? Character.digit(name.charAt(i + 2), 16) : -1;
                if (hi < 0 || lo < 0) {
                    throw badEscape(name, i);
                }
                pending.write(hi * 16 + lo);
                i += 3;
            } else {
                flush(pending, sb, name);
                sb.append(c);
                i++;
            }
        }
        flush(pending, sb, name);
        return sb.toString();
    }

    private static IllegalArgumentException badEscape(String name, int i) {
        return new IllegalArgumentException("folder name '" + name + "': '%' at position " + i
                + " is not followed by two hex digits (not written by this program)");
    }

    private static void flush(ByteArrayOutputStream pending, StringBuilder sb, String name) {
        if (pending.size() == 0) {
            return;
        }
        try {
            sb.append(StandardCharsets.UTF_8.newDecoder()
                    .onMalformedInput(CodingErrorAction.REPORT)
                    .onUnmappableCharacter(CodingErrorAction.REPORT)
                    .decode(ByteBuffer.wrap(pending.toByteArray())));
        } catch (CharacterCodingException e) {
            throw new IllegalArgumentException("folder name '" + name + "': percent-encoded bytes are not UTF-8");
        }
        pending.reset();
    }

    /** Whether {@code name} is one of the writers' own (temporary) names, which no ID encodes to. */
    public static boolean isInternal(String name) {
        return name.startsWith(".");
    }

    private static String abbreviate(String id) {
        return id.length() <= 60 ? id : id.substring(0, 57) + "...";
    }
}
