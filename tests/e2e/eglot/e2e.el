;;; e2e.el --- Emacs Eglot (batch mode) against mgfls  -*- lexical-binding: t -*-
;; Diagnostics through Flymake, hover, incremental edits (Eglot sends several changes per
;; notification), the workspace/configuration pull answered from `eglot-workspace-configuration',
;; the dynamic file-watcher registration, navigation, completion at point, rename, and shutdown.  Prints one line per check, PASS at the
;; end, and exits 1 on any failure.
(require 'eglot)
(require 'cl-lib)

(defvar e2e-failures 0)
(defun e2e-check (ok what)
  (princ (format "%s %s\n" (if ok "ok  " "FAIL") what))
  (unless ok (cl-incf e2e-failures)))

(define-derived-mode mgf-mode prog-mode "MGF")
(add-to-list 'auto-mode-alist '("\\.mgf\\'" . mgf-mode))
(add-to-list 'eglot-server-programs `(mgf-mode . (,(getenv "MGFLS"))))
(setq-default eglot-workspace-configuration '(:mgf (:lint (:fromEglot t))))
(setq eglot-sync-connect t eglot-connect-timeout 10)

(defun e2e-pump ()
  (accept-process-output nil 0.05)
  ;; Eglot sends buffered changes from an idle timer, and idle timers never fire in batch mode.
  (when (and (bound-and-true-p eglot--managed-mode) eglot--recent-changes)
    (eglot--signal-textDocument/didChange))
  (when (bound-and-true-p flymake-mode) (flymake-start)))

(defun e2e-wait (pred seconds)
  (let ((deadline (+ (float-time) seconds)) ok)
    (while (and (not (setq ok (funcall pred))) (< (float-time) deadline)) (e2e-pump))
    ok))

(defun e2e-codes ()
  "Sorted CODE@LINE:COLUMN of the buffer's Flymake diagnostics (line 1-based, column 0-based)."
  (let (out)
    (dolist (d (flymake-diagnostics))
      (let ((text (flymake-diagnostic-text d)) (beg (flymake-diagnostic-beg d)))
        (when (string-match "\\[\\(MGF[0-9]+\\)\\]" text)
          (push (format "%s@%d:%d" (match-string 1 text) (line-number-at-pos beg)
                        (- beg (save-excursion (goto-char beg) (line-beginning-position))))
                out))))
    (mapconcat #'identity (sort out #'string<) " ")))

(defun e2e-hover (line character)
  (let ((r (jsonrpc-request (eglot-current-server) :textDocument/hover
                            (list :textDocument (list :uri (eglot--path-to-uri buffer-file-name))
                                  :position (list :line line :character character)))))
    (or (plist-get (plist-get r :contents) :value) "")))

(defun e2e-main ()
  (find-file "typos.mgf")
  (apply #'eglot (eglot--guess-contact))  ; eglot-ensure needs a command loop
  (let ((server (eglot-current-server)) expected)
    ;; `corner` is unused while its only use is misspelt (MGF205).
    (setq expected "MGF101@4:1 MGF101@5:0 MGF101@6:0 MGF101@7:0 MGF101@8:0 MGF114@2:0 MGF205@3:2")
    (e2e-check (e2e-wait (lambda () (equal (e2e-codes) expected)) 15)
               (format "diagnostics on open: %s" (e2e-codes)))
    (e2e-check (cl-some (lambda (d) (equal (flymake-diagnostic-text d)
                                           "mgf [MGF101]: unknown entity `Sph`; did you mean `sph`?"))
                        (flymake-diagnostics))
               "message of line 5 as Flymake shows it")
    (e2e-check (eq (flymake-diagnostic-type (car (flymake-diagnostics))) 'eglot-warning)
               "warnings are warnings")
    ;; Eglot 1.9 without markdown-mode asks for plain text: the server's plain-text rendering
    ;; marks the hovered argument with brackets.
    (e2e-check (string-prefix-p "v — get or set the vertex context\n\nv [id [= [template]]]"
                                (e2e-hover 2 0))
               "plain-text hover on `v`")
    (e2e-check (equal (e2e-hover 7 0) "") "no hover on the unknown entity `cylinder`")
    ;; Replace `Sph` by `sph`: Eglot sends a deletion and an insertion in one notification.
    (goto-char (point-min)) (forward-line 4) (delete-char 1) (insert "s")
    ;; And `cylinder` -> `cyl` (a deletion in the middle of a word).
    (goto-char (point-min)) (forward-line 7) (forward-char 3) (delete-char 5)
    ;; `cyl corner 1 corner` has both ends at the same vertex (MGF301).
    (setq expected "MGF101@4:1 MGF101@6:0 MGF101@7:0 MGF114@2:0 MGF301@8:4")
    (e2e-check (e2e-wait (lambda () (equal (e2e-codes) expected)) 15)
               (format "diagnostics after edits: %s" (e2e-codes)))
    (e2e-check (string-prefix-p "cyl v1 [radius] v2" (e2e-hover 7 11))
               "hover on an argument after the edit")
    (e2e-check (string-prefix-p "corner — vertex, defined at line 3\n\np (0, 0, 0)" (e2e-hover 7 13))
               "plain-text hover on a vertex name: its definition and values")
    ;; Configuration: Eglot answers the pull from eglot-workspace-configuration, and pushes it too.
    (let ((status nil))
      (e2e-wait (lambda ()
                  (setq status (jsonrpc-request server :mgf/serverStatus eglot--{}))
                  (> (plist-get (plist-get status :settings) :pullResponses) 0))
                10)
      (let ((settings (plist-get status :settings)))
        (e2e-check (eq (plist-get (plist-get (plist-get settings :pulled) :lint) :fromEglot) t)
                   "workspace/configuration pulled section mgf")
        (e2e-check (eq (plist-get (plist-get (plist-get settings :pushed) :lint) :fromEglot) t)
                   "didChangeConfiguration pushed the same settings"))
      (e2e-check (eq (plist-get (plist-get status :watchedFiles) :registered) t)
                 "file watchers registered dynamically"))
    ;; Navigation across an include, in a second buffer of the same project (same server).
    (with-current-buffer (find-file-noselect "nav_scene.mgf")
      (e2e-check (e2e-wait (lambda () (bound-and-true-p eglot--managed-mode)) 10)
                 "nav_scene.mgf is managed by the same server")
      ;; Eglot's own xref backend: the definition of `p0` on `f p0 p1 p2` (line 8, column 3).
      (goto-char (point-min)) (forward-line 7) (forward-char 4)
      (let* ((items (xref-backend-definitions 'eglot (xref-backend-identifier-at-point 'eglot)))
             (loc (and items (xref-item-location (car items)))))
        (e2e-check (and loc (equal (file-name-nondirectory (xref-location-group loc)) "nav_lib.mgf")
                        (= (xref-location-line loc) 4))
                   (format "xref definition of p0: %s line %s"
                           (and loc (xref-location-group loc)) (and loc (xref-location-line loc)))))
      (let* ((r (jsonrpc-request server :textDocument/definition
                                 (list :textDocument (list :uri (eglot--path-to-uri buffer-file-name))
                                       :position (list :line 8 :character 0))))
             (start (plist-get (plist-get r :range) :start)))
        (e2e-check (and (string-suffix-p "/nav_scene.mgf" (plist-get r :uri))
                        (equal (plist-get start :line) 5) (equal (plist-get start :character) 0))
                   "definition of the closing xf is its opening xf"))
      (e2e-check (equal (e2e-hover 7 7)
                        "p1 — vertex, defined at nav_lib.mgf:6\n\np (1, 0, 0)\n\nin world space (under -t 0 0 2): p (1, 0, 2)")
                 (format "plain-text hover on a face vertex: %S" (e2e-hover 7 7)))
      ;; Completion through Eglot's completion-at-point function, after `p2' on line 8.
      (goto-char (point-min)) (forward-line 7) (end-of-line)
      (let* ((capf (eglot-completion-at-point))
             (names (and capf (all-completions "" (nth 2 capf)))))
        (e2e-check (equal (sort (copy-sequence names) #'string<) '("p0" "p1" "p2"))
                   (format "completion at point: %s" (mapconcat #'substring-no-properties names " "))))
      ;; eglot-rename applies the workspace edit to this buffer and to the included file, after
      ;; asking to proceed (answered yes).
      (goto-char (point-min)) (forward-line 7) (forward-char 7)
      (cl-letf (((symbol-function 'y-or-n-p) (lambda (&rest _) t)))
        (eglot-rename "q1"))
      (let ((lib (find-buffer-visiting (expand-file-name "nav_lib.mgf"))))
        (e2e-check (and (string-match-p "^\tf p0 q1 p2$" (buffer-string)) lib
                        (with-current-buffer lib (string-match-p "^v q1 =$" (buffer-string))))
                   "eglot-rename renamed p1 in both files")))
    ;; (Eglot would report file changes through file-notify, but batch-mode Emacs never delivers
    ;; file-notify events, so the events themselves are covered by the Node client test.)
    (let ((proc (jsonrpc--process server)))
      ;; eglot-shutdown signals an error if `shutdown' fails or times out; after `exit' it kills
      ;; the process at once, so the exit status is Eglot's, not ours.
      (eglot-shutdown server)
      (e2e-check (not (process-live-p proc)) "shutdown answered, server gone"))))

(condition-case err (e2e-main)
  (error (e2e-check nil (format "script error: %S" err))))
(when (= e2e-failures 0) (princ "PASS\n"))
(kill-emacs (if (= e2e-failures 0) 0 1))
