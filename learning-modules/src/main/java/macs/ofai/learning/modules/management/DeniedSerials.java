package macs.ofai.learning.modules.management;

import java.io.IOException;
import java.math.BigInteger;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.nio.file.attribute.BasicFileAttributes;
import java.nio.file.attribute.FileTime;
import java.util.HashSet;
import java.util.List;
import java.util.Set;

import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The deny list of a deployment: serial numbers of certificates its CA issued that are refused
 * all the same (a host that was revoked). The file holds one serial a line in hexadecimal, as
 * {@code keytool -printcert} and {@link DeploymentCertificates} write it (an optional {@code 0x}
 * and {@code :} separators are accepted); {@code #} starts a comment, blank lines are ignored.
 *
 * <p>The file is looked at again before each check and re-read when its modification time or
 * size changed, so that revoking a host takes effect at once on every running module that reads
 * the same file. A change that does not parse is logged and the list read before stays in force
 * (a typo must not let revoked hosts in, nor lock every host out).
 */
final class DeniedSerials {

    private static final Logger LOG = LoggerFactory.getLogger(DeniedSerials.class);

    /** No deny list: nothing is denied. */
    static final DeniedSerials NONE = new DeniedSerials(null, null, Set.of(), null, -1);

    private final Path file;
    private final String where;
    private volatile Set<BigInteger> serials;
    private volatile FileTime modified;
    private volatile long size;

    private DeniedSerials(Path file, String where, Set<BigInteger> serials, FileTime modified, long size) {
        this.file = file;
        this.where = where;
        this.serials = serials;
        this.modified = modified;
        this.size = size;
    }

    /**
     * Reads the deny list at {@code file}.
     *
     * @param where     how messages name the file (its parameter)
     * @param parameter the config parameter naming it, or null
     * @throws TlsSetupException if it is missing, unreadable or a line is not a serial number
     */
    static DeniedSerials read(Path file, String where, String parameter) throws TlsSetupException {
        try {
            TlsSettings.checkTrusted(file, where, parameter);
            BasicFileAttributes a = Files.readAttributes(file, BasicFileAttributes.class);
            return new DeniedSerials(file, where, parse(file, where), a.lastModifiedTime(), a.size());
        } catch (NoSuchFileException e) {
            throw new TlsSetupException(parameter, where + ": no such deny list " + file);
        } catch (IOException e) {
            throw new TlsSetupException(parameter, where + ": cannot read " + file + ": " + e.getMessage(), e);
        } catch (IllegalArgumentException e) {
            throw new TlsSetupException(parameter, e.getMessage(), e);
        }
    }

    private static Set<BigInteger> parse(Path file, String where) throws IOException {
        List<String> lines = Files.readAllLines(file, StandardCharsets.UTF_8);
        Set<BigInteger> out = new HashSet<>();
        for (int i = 0; i < lines.size(); i++) {
            String s = lines.get(i);
            int hash = s.indexOf('#');
            if (hash >= 0) {
                s = s.substring(0, hash);
            }
            s = s.strip().replace(":", "");
            if (s.isEmpty()) {
                continue;
            }
            if (s.startsWith("0x") || s.startsWith("0X")) {
                s = s.substring(2);
            }
            if (!s.matches("[0-9A-Fa-f]{1,64}")) {
                throw new IllegalArgumentException(where + ": " + file + " line " + (i + 1) + ": '" + lines.get(i).strip()
                        + "' is not a certificate serial number (hexadecimal)");
            }
            out.add(new BigInteger(s, 16));
        }
        return Set.copyOf(out);
    }

    /** Whether {@code serial} is denied, after re-reading the file if it changed. */
    boolean denies(BigInteger serial) {
        refresh();
        return serials.contains(serial);
    }

    /** The serials denied now. */
    Set<BigInteger> serials() {
        refresh();
        return serials;
    }

    private void refresh() {
        if (file == null) {
            return;
        }
        try {
            BasicFileAttributes a = Files.readAttributes(file, BasicFileAttributes.class);
            if (a.lastModifiedTime().equals(modified) && a.size() == size) {
                return;
            }
            synchronized (this) {
                if (a.lastModifiedTime().equals(modified) && a.size() == size) {
                    return;
                }
                try {
                    serials = parse(file, where);
                    LOG.info("TLS deny list " + file + " re-read: " + serials.size()
                            + " serial(s) denied");
                } catch (IllegalArgumentException | IOException e) {
                    LOG.error("TLS deny list changed but cannot be read, the list read"
                            + " before stays in force: " + e.getMessage());
                }
                modified = a.lastModifiedTime();
                size = a.size();
            }
        } catch (IOException e) {
            if (modified != null) {
                LOG.error("TLS deny list " + file + " is gone or unreadable (" + e
                        + "); the list read before stays in force");
                modified = null;
            }
        }
    }
}
