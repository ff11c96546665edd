package macs.ofai.learning.modules.it;

import java.io.FilterOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.net.ServerSocket;
import java.net.Socket;
import java.rmi.server.RMISocketFactory;

import macs.ofai.learning.modules.management.RmiEndpoints;
import macs.ofai.learning.modules.rmi.ApplicationSpacesModuleInterface;

/**
 * A client that begins to add a large TrajectorySet over a deliberately slow connection, says
 * "MIDCALL" once part of it is on the wire, and goes on slowly, so that a test can kill it in the
 * middle of the call. Arguments: the module URL, the space ID.
 */
public final class RudeClient {
    private RudeClient() {
    }

    public static void main(String[] args) throws Exception {
        RMISocketFactory.setSocketFactory(new RMISocketFactory() {
            @Override
            public Socket createSocket(String host, int port) throws IOException {
                return new Socket(host, port) {
                    private OutputStream slow;

                    @Override
                    public synchronized OutputStream getOutputStream() throws IOException {
                        if (slow == null) {
                            slow = new Throttled(super.getOutputStream());
                        }
                        return slow;
                    }
                };
            }

            @Override
            public ServerSocket createServerSocket(int port) throws IOException {
                return new ServerSocket(port);
            }
        });
        ApplicationSpacesModuleInterface m = RmiEndpoints.ModuleURL.parse(args[0]).lookup(ApplicationSpacesModuleInterface.class);
        m.addTrajectorySet(args[1], TestSets.of("rude", 4, 200_000)); // 1,000,000 samples: within a set's maximum
        System.out.println("DONE (should have been killed)");
    }

    /** Writes at about 1 MB/s in 8 KB chunks; says MIDCALL after 256 KB. */
    static final class Throttled extends FilterOutputStream {
        private long written;
        private boolean said;

        Throttled(OutputStream out) {
            super(out);
        }

        @Override
        public void write(byte[] b, int off, int len) throws IOException {
            while (len > 0) {
                int n = Math.min(len, 8192);
                out.write(b, off, n);
                out.flush();
                off += n;
                len -= n;
                written += n;
                if (written > 256 * 1024 && !said) {
                    said = true;
                    System.out.println("MIDCALL");
                    System.out.flush();
                }
                if (written > 64 * 1024) {
                    try {
                        Thread.sleep(8);
                    } catch (InterruptedException e) {
                        throw new IOException(e);
                    }
                }
            }
        }

        @Override
        public void write(int b) throws IOException {
            write(new byte[] {(byte) b}, 0, 1);
        }
    }
}
